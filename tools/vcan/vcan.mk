# tools/vcan/vcan.mk — the SocketCAN tests on a real vcan.
#   make vcan-test     on this host if its kernel has CAN, else in a Debian
#                      kernel under qemu (tools/vcan/run.sh; downloads cached in
#                      build/vcan/cache). `make test` runs them too
#                      (tests/sh/vcan.sh calls tools/vcan/run.sh).
VCAN_TOOLS := $(BUILD)/tools/rig-synth $(BUILD)/vcan/vcan-guest $(BUILD)/vcan/vcan-guest-asan \
              $(BUILD)/vcan/trial-60s.log

.PHONY: vcan-test vcan-tools
vcan-tools: $(VCAN_TOOLS)
test-unit: $(VCAN_TOOLS)

$(BUILD)/tools/rig-synth: tools/vcan/rig-synth.c $(LIB_HAL)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< $(LIB_HAL) $(LDLIBS) -o $@

# static: it runs inside the guest's initramfs, which has no C library
$(BUILD)/vcan/vcan-guest: tools/vcan/vcan_guest.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(filter-out -fsanitize%,$(CFLAGS_BASE)) -static tools/vcan/vcan_guest.c $(HAL_SRC) $(LDLIBS) -o $@

$(BUILD)/vcan/vcan-guest-asan: tools/vcan/vcan_guest.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -g -O1 -D_DEFAULT_SOURCE -I. $(SAN_FLAGS) tools/vcan/vcan_guest.c $(HAL_SRC) $(LDLIBS) -o $@

# the SYNTHETIC 60 s, 1 kHz trial replayed by canplayer (sidecar .txt says so)
$(BUILD)/vcan/trial-60s.log: $(BUILD)/tools/rig-synth
	@mkdir -p $(dir $@)
	$(BUILD)/tools/rig-synth --seconds 60 --touchdown-s 5 $@

vcan-test: deps $(VCAN_TOOLS) $(HAL_ASAN_TESTS)
	@BUILD=$(BUILD) sh tools/vcan/run.sh
