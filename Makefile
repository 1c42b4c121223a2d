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
DATA_FILES:= $(sort $(filter-out data/trials/recorded/%,$(wildcard data/*/*.ini data/*/*/*.ini)))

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
	$(CC) $(CFLAGS_BASE) -I. -Wno-overlength-strings -c $< -o $@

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

# the main job: report in reproduce-out/ (REPRO_ARGS for more, e.g. --evals 9000)
reproduce: all
	$(BUILD)/landing reproduce $(REPRO_ARGS)

check: deps
	@sh tools/check.sh

clean:
	rm -rf build

-include $(shell find $(BUILD)/obj $(BUILD)/tests -name '*.d' 2>/dev/null)

# ===============================================================# Embedded target and determinism (owner: branch `target`; target/README.md)
#
#   make target-build  Cortex-M4F and Cortex-M3 ELFs of the target test
#                      program (target/, linker/cortex-m4.ld) and the host
#                      runner build/target/host/<variant>/host_run in several
#                      compiler/optimisation variants
#   make target-test   target-build, then tests/sh/target.sh: qemu runs, host
#                      vs target hashes, footprint and budgets, no-FP/no-heap
#                      scans. `make test` runs it too (test-unit depends on
#                      target-build below).
#   make bench-insn    exact per-step instruction counts on Cortex-M4/M3 (TCG
#                      plugin tools/qemu-plugin/insn_count.c) and host
#                      callgrind Ir per step; prints numbers, not a test
# ======================================================================
TGT_PREFIX    ?= arm-none-eabi-
TGT_CC        := $(TGT_PREFIX)gcc
TGT_CLANG     ?= clang
TGT_DIR       := $(BUILD)/target
TGT_GEN       := $(BUILD)/gen/target
TGT_LD_SCRIPT := linker/cortex-m4.ld
TGT_CORE_SRC  := $(sort $(wildcard core/*.c))
TGT_SCN_SRC   := $(sort $(wildcard target/scn_*.c))
TGT_SHARED_SRC:= $(TGT_CORE_SRC) target/fields.c target/fmt.c target/run.c $(TGT_SCN_SRC)
TGT_RT_SRC    := target/startup.c target/semihost.c target/main.c
TGT_GEN_SRC   := $(sort $(wildcard tools/target/gen_*.c))
TGT_GEN_INC   := $(TGT_GEN_SRC:tools/target/%.c=$(TGT_GEN)/%.inc)
TGT_REGISTRY  := $(TGT_GEN)/scenarios.c
TGT_HDRS      := $(wildcard core/*.h host/*.h target/*.h tools/target/*.h)
TGT_INC       := -I. -I$(TGT_GEN)

# the target build: the product's number type (fixed), no libc, no FPU use.
# -mgeneral-regs-only (TGT_NOFP_m4): without it GCC 12 moves int64_t values
# through VFP registers (vldr/vstr d7, vpush {d8}) in the hard-float build,
# which faults with the FPU off and drags FP context into every interrupt;
# with it, any floating-point type in the target code is a compile error.
# The objects keep the hard-float ABI, so they link into an FPU application.
TGT_CPU_m4    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
TGT_NOFP_m4   := -mgeneral-regs-only
TGT_CPU_m3    := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
TGT_NOFP_m3   :=
TGT_CFLAGS    := $(CSTD) $(WARN) -O2 -g -ffreestanding -ffunction-sections -fdata-sections \
                 -DLM_FREESTANDING $(TGT_INC)
TGT_LDFLAGS   := -nostdlib -T $(TGT_LD_SCRIPT) -Wl,--gc-sections
TGT_CPUS      := m4 m3
TGT_ELFS      := $(TGT_CPUS:%=$(TGT_DIR)/%/lm_target.elf)

# host variants of the same scenarios; all must print the target's hashes
TGT_HOST_VARIANTS := gcc-O0 gcc-O2 gcc-O3 gcc-O2-portable clang-O2 clang-O3-portable gcc-O1-ubsan
TGT_HCC_gcc-O0            := $(CC)
TGT_HOPT_gcc-O0           := -O0
TGT_HCC_gcc-O2            := $(CC)
TGT_HOPT_gcc-O2           := -O2
TGT_HCC_gcc-O3            := $(CC)
TGT_HOPT_gcc-O3           := -O3
TGT_HCC_gcc-O2-portable   := $(CC)
TGT_HOPT_gcc-O2-portable  := -O2 -DFX_PORTABLE_128
TGT_HCC_clang-O2          := $(TGT_CLANG)
TGT_HOPT_clang-O2         := -O2
TGT_HCC_clang-O3-portable := $(TGT_CLANG)
TGT_HOPT_clang-O3-portable:= -O3 -DFX_PORTABLE_128
TGT_HCC_gcc-O1-ubsan   := $(CC)
TGT_HOPT_gcc-O1-ubsan  := -O1 -fsanitize=undefined -fno-sanitize-recover=undefined
TGT_HCFLAGS   := $(CSTD) $(WARN) -g -D_DEFAULT_SOURCE $(TGT_INC)
TGT_HOST_RUNS := $(TGT_HOST_VARIANTS:%=$(TGT_DIR)/host/%/host_run)
TGT_PLUGIN    := $(TGT_DIR)/plugin/libinsn_count.so

.PHONY: target-build target-test bench-insn tgt-force
test-unit: target-build

TGT_GEN_TOOLS := $(TGT_GEN_SRC:tools/target/%.c=$(TGT_DIR)/tools/%)
target-build: $(TGT_ELFS) $(TGT_HOST_RUNS) $(TGT_DIR)/m4/neg_heap.o \
              $(TGT_DIR)/m4/neg_float.o $(TGT_DIR)/m3/neg_float.o $(TGT_GEN_TOOLS) $(TGT_GEN_INC)

target-test: deps
	@$(MAKE) --no-print-directory target-build
	@BUILD=$(BUILD) sh tests/sh/target.sh

bench-insn: deps
	@$(MAKE) --no-print-directory target-build $(TGT_PLUGIN)
	@BUILD=$(BUILD) sh tools/target/bench_insn.sh

# scenario registry: every "const lm_scenario LM_SCENARIO(id)" line of target/scn_*.c
$(TGT_REGISTRY): $(TGT_SCN_SRC) Makefile
	@mkdir -p $(dir $@)
	@ids=$$(sed -n 's/^const lm_scenario LM_SCENARIO(\([A-Za-z0-9_]*\)).*/\1/p' $(TGT_SCN_SRC) /dev/null); \
	{ echo '/* generated by the Makefile from target/scn_*.c -- do not edit */'; \
	  echo '#include "target/scenario.h"'; \
	  for i in $$ids; do echo "extern const lm_scenario lm_scn_$$i;"; done; \
	  echo 'const lm_scenario *const lm_scenarios[] = {'; \
	  for i in $$ids; do echo "    &lm_scn_$$i,"; done; \
	  echo '    0'; echo '};'; } > $@.tmp && mv $@.tmp $@

# model-constant generators: tools/target/gen_X.c -> build/gen/target/gen_X.inc
$(TGT_DIR)/tools/gen_%: tools/target/gen_%.c tools/target/modelgen.c target/fields.c $(TGT_HDRS) $(LIB_HOST) $(LIB_CORE_Q) $(LIB_FX)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(TGT_INC) tools/target/gen_$*.c tools/target/modelgen.c target/fields.c \
	    $(LIB_HOST) $(LIB_CORE_Q) $(LIB_FX) $(LDLIBS) -o $@
$(TGT_GEN)/gen_%.inc: $(TGT_DIR)/tools/gen_% $(DATA_FILES)
	@mkdir -p $(dir $@)
	$(TGT_DIR)/tools/gen_$* $@ .

# target objects and ELF, per CPU ($(1) = m4 | m3); the neg_* objects are
# negative tests for tests/sh/target.sh, built without TGT_NOFP on purpose
define TGT_CPU_RULES
$(TGT_DIR)/$(1)/cflags: tgt-force
	@mkdir -p $$(dir $$@)
	@echo '$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_NOFP_$(1)) $(TGT_CFLAGS) $(TGT_LDFLAGS)' | cmp -s - $$@ || \
	    echo '$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_NOFP_$(1)) $(TGT_CFLAGS) $(TGT_LDFLAGS)' > $$@
$(TGT_DIR)/$(1)/obj/%.o: %.c $(TGT_DIR)/$(1)/cflags | $(TGT_GEN_INC)
	@mkdir -p $$(dir $$@)
	$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_NOFP_$(1)) $(TGT_CFLAGS) -MMD -MP -c $$< -o $$@
$(TGT_DIR)/$(1)/obj/registry.o: $(TGT_REGISTRY) $(TGT_DIR)/$(1)/cflags
	@mkdir -p $$(dir $$@)
	$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_NOFP_$(1)) $(TGT_CFLAGS) -c $$< -o $$@
$(TGT_DIR)/$(1)/neg_%.o: tools/target/neg_%.c $(TGT_DIR)/$(1)/cflags
	@mkdir -p $$(dir $$@)
	$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_CFLAGS) -c $$< -o $$@
TGT_OBJ_$(1) := $(patsubst %.c,$(TGT_DIR)/$(1)/obj/%.o,$(TGT_SHARED_SRC) $(TGT_RT_SRC)) $(TGT_DIR)/$(1)/obj/registry.o
$(TGT_DIR)/$(1)/lm_target.elf: $$(TGT_OBJ_$(1)) $(TGT_LD_SCRIPT)
	@echo '$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_CFLAGS) $$(TGT_OBJ_$(1)) $(TGT_LDFLAGS) -lgcc' > $(TGT_DIR)/$(1)/link.cmd
	$(TGT_CC) $(TGT_CPU_$(1)) $(TGT_CFLAGS) $$(TGT_OBJ_$(1)) $(TGT_LDFLAGS) \
	    -Wl,-Map=$(TGT_DIR)/$(1)/lm_target.map -lgcc -o $$@
endef
$(foreach c,$(TGT_CPUS),$(eval $(call TGT_CPU_RULES,$(c))))

# host runners, per variant ($(1)); the scenario code is built freestanding
define TGT_HOST_RULES
$(TGT_DIR)/host/$(1)/cflags: tgt-force
	@mkdir -p $$(dir $$@)
	@echo '$(TGT_HCC_$(1)) $(TGT_HCFLAGS) $(TGT_HOPT_$(1))' | cmp -s - $$@ || \
	    echo '$(TGT_HCC_$(1)) $(TGT_HCFLAGS) $(TGT_HOPT_$(1))' > $$@
$(TGT_DIR)/host/$(1)/free/%.o: %.c $(TGT_DIR)/host/$(1)/cflags | $(TGT_GEN_INC)
	@mkdir -p $$(dir $$@)
	$(TGT_HCC_$(1)) $(TGT_HCFLAGS) $(TGT_HOPT_$(1)) -DLM_FREESTANDING -MMD -MP -c $$< -o $$@
$(TGT_DIR)/host/$(1)/hosted/%.o: %.c $(TGT_DIR)/host/$(1)/cflags
	@mkdir -p $$(dir $$@)
	$(TGT_HCC_$(1)) $(TGT_HCFLAGS) $(TGT_HOPT_$(1)) -MMD -MP -c $$< -o $$@
$(TGT_DIR)/host/$(1)/registry.o: $(TGT_REGISTRY) $(TGT_DIR)/host/$(1)/cflags
	@mkdir -p $$(dir $$@)
	$(TGT_HCC_$(1)) $(TGT_HCFLAGS) $(TGT_HOPT_$(1)) -DLM_FREESTANDING -c $$< -o $$@
TGT_HOBJ_$(1) := $(patsubst %.c,$(TGT_DIR)/host/$(1)/free/%.o,$(TGT_SHARED_SRC)) \
                 $(patsubst %.c,$(TGT_DIR)/host/$(1)/hosted/%.o,tools/target/host_run.c tools/target/modelgen.c) \
                 $(TGT_DIR)/host/$(1)/registry.o
$(TGT_DIR)/host/$(1)/host_run: $$(TGT_HOBJ_$(1))
	$(TGT_HCC_$(1)) $(TGT_HOPT_$(1)) $$(TGT_HOBJ_$(1)) -o $$@
endef
$(foreach v,$(TGT_HOST_VARIANTS),$(eval $(call TGT_HOST_RULES,$(v))))

# the instruction-count plugin (host shared object loaded by qemu)
$(TGT_PLUGIN): tools/qemu-plugin/insn_count.c
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -O2 -D_DEFAULT_SOURCE -shared -fPIC -fvisibility=hidden $< -o $@

-include $(shell find $(TGT_DIR) -name '*.d' 2>/dev/null)
# ======================================================================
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
	$(CC) $(filter-out -fsanitize%,$(CFLAGS_BASE)) -static tools/vcan/vcan_guest.c $(HAL_SRC) $(LDLIBS) -o $@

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

# Per-feature rule files (one per subsystem: rig, synth/diagnose, bench, ...).
-include $(sort $(wildcard mk/*.mk))
