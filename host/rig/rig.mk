# host/rig/rig.mk — live rig mode (host/rig/README.md)
#   make rig-tools      build/tools/rig-trial (SYNTHETIC trial logs with TD frames,
#                       commands and injected faults), build/tools/rig-check
#                       (compares prediction frames of two logs), the static
#                       build/vcan/landing-static for the qemu guest
#   make bench-rig      build/landing bench-rig on the host loopback, 60 s
#   make bench-rig-vcan the same on vcan inside the qemu guest (tools/rig/vm.sh)
#   make rig-vm-test    the rig's vcan tests in the guest (also in make test:
#                       tests/sh/vcan_rig.sh)
RIG_TOOLS    := $(BUILD)/tools/rig-trial $(BUILD)/tools/rig-check $(BUILD)/vcan/landing-static \
                $(BUILD)/vcan/rig-check-static
BENCH_SECONDS ?= 60
# the guest's binaries are static (its initramfs has no C library) except in
# sanitizer builds (make check), which cannot link statically: tools/rig/vm.sh
# then copies the libraries ldd names into the guest
RIG_STATIC   := $(if $(findstring -fsanitize,$(OPT) $(EXTRA_CFLAGS)),,-static)


.PHONY: rig-tools bench-rig bench-rig-vcan rig-vm-test
rig-tools: $(RIG_TOOLS)
test-unit: $(RIG_TOOLS)

$(BUILD)/tools/rig-trial: tools/rig/rig-trial.c $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< $(LIBS) $(LDLIBS) -o $@

$(BUILD)/tools/rig-check: tools/rig/rig-check.c $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< $(LIBS) $(LDLIBS) -o $@

# static: the qemu guest's initramfs has no C library of its own
$(BUILD)/vcan/landing-static: $(MAIN_OBJ) $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(RIG_STATIC) $(MAIN_OBJ) $(LIBS) $(LDLIBS) -o $@

$(BUILD)/vcan/rig-check-static: tools/rig/rig-check.c $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(RIG_STATIC) $< $(LIBS) $(LDLIBS) -o $@

bench-rig: all
	$(BUILD)/landing bench-rig --backend loopback --seconds $(BENCH_SECONDS) --format csv

bench-rig-vcan: deps all $(RIG_TOOLS) $(VCAN_TOOLS) $(HAL_ASAN_TESTS)
	@BUILD=$(BUILD) BENCH_SECONDS=$(BENCH_SECONDS) sh tools/rig/vm.sh bench

rig-vm-test: deps all $(RIG_TOOLS) $(VCAN_TOOLS) $(HAL_ASAN_TESTS)
	@BUILD=$(BUILD) sh tools/rig/vm.sh test

# callgrind instruction counts of the engine per landing sample (tools/rig/insn.sh)
.PHONY: bench-rig-insn
bench-rig-insn: deps all $(BUILD)/tools/rig-trial
	@BUILD=$(BUILD) sh tools/rig/insn.sh
