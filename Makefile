# Landing-rig simulation core — top-level build.
#
#   make               core libraries (fixed and double) and build/landing
#   make test          build and run every test; ends "N passed, N failed"
#   make check         static analysis (cppcheck + MISRA report, gcc -fanalyzer)
#                      and the unit tests under ASan+UBSan
#   make reproduce     the main job: build/landing reproduce
#   WERROR=1           turn warnings into errors (CI sets it)
#
# The core (core/*.c) is compiled twice: fixed point (the product, suffix _q)
# and double (the reference, -DLM_REAL_DOUBLE, suffix _d). host/sim_*.c are
# the bridges between the double-valued harness and each build, so they are
# compiled twice as well.

CC      ?= cc
BUILD   ?= build
OPT     ?= -O2 -g
WARN    := -Wall -Wextra -pedantic -Wshadow -Wstrict-prototypes -Wformat=2 -Wvla
ifeq ($(WERROR),1)
WARN    += -Werror
endif
CSTD    := -std=c99
CFLAGS_BASE := $(CSTD) $(WARN) $(OPT) -D_DEFAULT_SOURCE $(EXTRA_CFLAGS)
LDLIBS  := -lm -lpthread

FX_SRC    := core/fx.c
CORE_SRC  := $(filter-out $(FX_SRC),$(wildcard core/*.c))
BRIDGE_SRC:= $(wildcard host/sim_*.c)
HOST_SRC  := $(filter-out $(BRIDGE_SRC) host/main.c,$(wildcard host/*.c))
HAL_SRC   := $(wildcard hal/*.c)
DATA_FILES:= $(sort $(wildcard data/*/*.ini data/*/*/*.ini))

FX_OBJ      := $(BUILD)/obj/fx/core/fx.o
CORE_Q_OBJ  := $(CORE_SRC:%.c=$(BUILD)/obj/q/%.o) $(BRIDGE_SRC:%.c=$(BUILD)/obj/q/%.o)
CORE_D_OBJ  := $(CORE_SRC:%.c=$(BUILD)/obj/d/%.o) $(BRIDGE_SRC:%.c=$(BUILD)/obj/d/%.o)
HOST_OBJ    := $(HOST_SRC:%.c=$(BUILD)/obj/host/%.o) $(HAL_SRC:%.c=$(BUILD)/obj/host/%.o) \
               $(BUILD)/obj/gen/embedded_data.o
MAIN_OBJ    := $(BUILD)/obj/host/host/main.o

LIB_FX     := $(BUILD)/libfx.a
LIB_CORE_Q := $(BUILD)/libcore_q.a
LIB_CORE_D := $(BUILD)/libcore_d.a
LIB_HOST   := $(BUILD)/libhost.a
LIBS       := $(LIB_HOST) $(LIB_CORE_Q) $(LIB_CORE_D) $(LIB_FX)

TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)

.PHONY: all test test-unit check reproduce clean deps
.DELETE_ON_ERROR:

all: $(BUILD)/landing $(LIB_CORE_Q) $(LIB_CORE_D)

$(BUILD)/obj/fx/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP -c $< -o $@

$(BUILD)/obj/q/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP -c $< -o $@

$(BUILD)/obj/d/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -DLM_REAL_DOUBLE -MMD -MP -c $< -o $@

$(BUILD)/obj/host/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP -c $< -o $@

$(BUILD)/tools/embed: tools/embed.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< -o $@

$(BUILD)/gen/embedded_data.c: $(BUILD)/tools/embed $(DATA_FILES)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/embed $@ $(DATA_FILES)

$(BUILD)/obj/gen/embedded_data.o: $(BUILD)/gen/embedded_data.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -Wno-overlength-strings -c $< -o $@

$(LIB_FX): $(FX_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(LIB_CORE_Q): $(CORE_Q_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(LIB_CORE_D): $(CORE_D_OBJ)
	@rm -f $@
	ar rcs $@ $^
$(LIB_HOST): $(HOST_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/landing: $(MAIN_OBJ) $(LIBS)
	$(CC) $(CFLAGS_BASE) $(MAIN_OBJ) $(LIBS) $(LDLIBS) -o $@

$(BUILD)/tests/%: tests/%.c tests/check.h $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP $< $(LIBS) $(LDLIBS) -o $@

# fx tests once more with the portable 128-bit paths forced, as on 32-bit ARM
$(BUILD)/tests/test_fx_portable: tests/test_fx.c tests/check.h core/fx.c core/fx.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -DFX_PORTABLE_128 tests/test_fx.c core/fx.c $(LDLIBS) -o $@

test-unit: all $(TEST_BIN) $(BUILD)/tests/test_fx_portable
	@BUILD=$(BUILD) sh tests/run.sh

test: deps
	@$(MAKE) --no-print-directory test-unit

deps:
	@sh tools/deps.sh test

reproduce: all
	$(BUILD)/landing reproduce

check: deps
	@sh tools/check.sh

clean:
	rm -rf build

-include $(shell find $(BUILD)/obj $(BUILD)/tests -name '*.d' 2>/dev/null)

# ---- HAL (issue 4): vcan integration tests, fuzzing, tools -------------------
#   make vcan-test     the SocketCAN tests on a real vcan: on this host if its
#                      kernel has CAN, else in a Debian kernel under qemu
#                      (tools/vcan/run.sh; downloads cached in build/vcan/cache)
#   make fuzz          libFuzzer on the log parser, the DBC parser and the frame
#                      decoder, FUZZ_SECONDS (default 30) each; FUZZ_SECONDS=300
#                      for the long runs
#   make hal-asan      the HAL unit tests under ASan + UBSan
# `make test` runs the vcan tests too (tests/sh/vcan.sh calls tools/vcan/run.sh)
# and the ASan/UBSan builds of the HAL unit tests (tests/sh/vcan_asan.sh).
FUZZ_SECONDS ?= 30
FUZZ_CC      ?= clang
SAN_FLAGS    := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
HAL_TESTS    := $(filter $(BUILD)/tests/test_hal_%,$(TEST_BIN))
HAL_ASAN_TESTS := $(HAL_TESTS:$(BUILD)/tests/%=$(BUILD)/asan/%)
HAL_TOOLS    := $(BUILD)/tools/rig-synth $(BUILD)/vcan/vcan-guest $(BUILD)/vcan/vcan-guest-asan \
                $(BUILD)/vcan/trial-60s.log $(HAL_ASAN_TESTS)
FUZZ_TARGETS := candump dbc decode

.PHONY: vcan-test fuzz hal-asan hal-tools

hal-tools: $(HAL_TOOLS)
test-unit: $(HAL_TOOLS)

$(BUILD)/tools/rig-synth: tools/vcan/rig-synth.c $(LIB_HOST)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< $(LIB_HOST) $(LDLIBS) -o $@

# static: it runs inside the guest's initramfs, which has no C library
$(BUILD)/vcan/vcan-guest: tools/vcan/vcan_guest.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -static tools/vcan/vcan_guest.c $(HAL_SRC) $(LDLIBS) -o $@

# the SYNTHETIC 60 s, 1 kHz trial replayed by canplayer (sidecar .txt says so)
$(BUILD)/vcan/trial-60s.log: $(BUILD)/tools/rig-synth
	@mkdir -p $(dir $@)
	$(BUILD)/tools/rig-synth --seconds 60 --touchdown-s 5 $@

vcan-test: deps $(HAL_TOOLS)
	@BUILD=$(BUILD) sh tools/vcan/run.sh

$(BUILD)/fuzz/fuzz_%: fuzz/fuzz_%.c $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -std=c99 -g -O1 -D_DEFAULT_SOURCE -fsanitize=fuzzer,address,undefined \
	    -fno-sanitize-recover=undefined $< $(filter-out hal/can_socketcan.c,$(HAL_SRC)) -lm -lpthread -o $@

fuzz:
	@sh tools/deps.sh fuzz
	@$(MAKE) --no-print-directory $(FUZZ_TARGETS:%=$(BUILD)/fuzz/fuzz_%)
	@BUILD=$(BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) sh fuzz/run.sh $(FUZZ_TARGETS)

# ASan + UBSan builds (gcc's runtimes come with gcc on Debian): the HAL unit
# tests (run by tests/sh/vcan_asan.sh) and the vcan test binary (run in the guest)
$(BUILD)/asan/test_hal_%: tests/test_hal_%.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -g -O1 -D_DEFAULT_SOURCE $(SAN_FLAGS) $< $(HAL_SRC) $(LDLIBS) -o $@

$(BUILD)/vcan/vcan-guest-asan: tools/vcan/vcan_guest.c tests/check.h $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -g -O1 -D_DEFAULT_SOURCE $(SAN_FLAGS) tools/vcan/vcan_guest.c $(HAL_SRC) $(LDLIBS) -o $@

hal-asan: $(HAL_ASAN_TESTS)
	@BUILD=$(BUILD) sh tests/sh/vcan_asan.sh
# ---- end of the HAL block ------------------------------------------------------
