# tests/target/target.mk — the Cortex-M determinism test (tests/target/README.md)
#
#   make target-build  Cortex-M4F and Cortex-M3 ELFs of the target test
#                      program (tests/target/, linker/cortex-m4.ld) and the host
#                      runner build/target/host/<variant>/host_run in several
#                      compiler/optimisation variants
#   make target-test   target-build, then tests/sh/target.sh: qemu runs, host
#                      vs target hashes, footprint and budgets, no-FP/no-heap
#                      scans. `make test` runs it too (test-unit depends on
#                      target-build below).
#   make bench-insn    exact per-step instruction counts on Cortex-M4/M3 (TCG
#                      plugin tools/qemu-plugin/insn_count.c) and host
#                      callgrind Ir per step; prints numbers, not a test
#   make bench-insn-csv  the same for the gymnast landings only, as CSV per CPU
#                      and model (issue 14)
TGT_PREFIX    ?= arm-none-eabi-
TGT_CC        := $(TGT_PREFIX)gcc
TGT_CLANG     ?= clang
TGT_DIR       := $(BUILD)/target
TGT_GEN       := $(BUILD)/gen/target
TGT_LD_SCRIPT := linker/cortex-m4.ld
TGT_CORE_SRC  := $(sort $(wildcard core/*.c))
TGT_SCN_SRC   := $(sort $(wildcard tests/target/scn_*.c))
TGT_SHARED_SRC:= $(TGT_CORE_SRC) tests/target/fields.c tests/target/fmt.c tests/target/run.c $(TGT_SCN_SRC)
TGT_RT_SRC    := tests/target/startup.c tests/target/semihost.c tests/target/main.c
TGT_GEN_SRC   := $(sort $(wildcard tests/target/tools/gen_*.c))
TGT_GEN_INC   := $(TGT_GEN_SRC:tests/target/tools/%.c=$(TGT_GEN)/%.inc)
TGT_REGISTRY  := $(TGT_GEN)/scenarios.c
TGT_HDRS      := $(wildcard core/*.h host/model/*.h tests/target/*.h tests/target/tools/*.h)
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
# -O3, as the host's core (issue 14, seventh pass: 3.6 % fewer Cortex-M4
# instructions a step than -O2, for 14 KiB more code; core/README.md).
# TGT_OPT_PRESSURE (issue 14, eighth pass, tenth session): the four options
# that keep 64-bit values in the Cortex-M's 13 registers instead of spilling
# them. GCC schedules before register allocation on ARM (not on x86-64),
# and that, the hoisting of partial redundancies (tree PRE) and the
# forwarding of single-use temporaries into their uses (TER) lengthen live
# ranges; -fira-loop-pressure makes the allocator weigh pressure in loops.
# Model 3 on the M4: 218 649 -> 200 987 instructions a step, each option
# measured by leaving it out (core/README.md, "Eighth pass"); code
# 218 328 -> 210 412 bytes. Results bit for bit the same: target-test
# requires the M4's and M3's hashes to equal the host build's, whose code
# the options do not touch. Instructions, not cycles: qemu has no timing model.
TGT_OPT_PRESSURE := -fno-schedule-insns -fira-loop-pressure -fno-tree-ter -fno-tree-pre
TGT_CFLAGS    := $(CSTD) $(WARN) -O3 $(TGT_OPT_PRESSURE) -g -ffreestanding -ffunction-sections -fdata-sections \
                 -DLM_FREESTANDING $(TGT_INC)
TGT_LDFLAGS   := -nostdlib -T $(TGT_LD_SCRIPT) -Wl,--gc-sections
TGT_CPUS      := m4 m3
TGT_ELFS      := $(TGT_CPUS:%=$(TGT_DIR)/%/lm_target.elf)

# host variants of the same scenarios; all must print the target's hashes
TGT_HOST_VARIANTS := gcc-O0 gcc-O2 gcc-O3 gcc-O2-portable clang-O2 clang-O3 clang-O3-portable gcc-O1-ubsan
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
TGT_HCC_clang-O3          := $(TGT_CLANG)
TGT_HOPT_clang-O3         := -O3
TGT_HCC_clang-O3-portable := $(TGT_CLANG)
TGT_HOPT_clang-O3-portable:= -O3 -DFX_PORTABLE_128
TGT_HCC_gcc-O1-ubsan   := $(CC)
TGT_HOPT_gcc-O1-ubsan  := -O1 -fsanitize=undefined -fno-sanitize-recover=undefined
TGT_HCFLAGS   := $(CSTD) $(WARN) -g -D_DEFAULT_SOURCE $(TGT_INC)
TGT_HOST_RUNS := $(TGT_HOST_VARIANTS:%=$(TGT_DIR)/host/%/host_run)
TGT_PLUGIN    := $(TGT_DIR)/plugin/libinsn_count.so

.PHONY: target-build target-test bench-insn bench-insn-csv tgt-force
test-unit: target-build

TGT_GEN_TOOLS := $(TGT_GEN_SRC:tests/target/tools/%.c=$(TGT_DIR)/tools/%)
target-build: $(BUILD)/landing $(TGT_ELFS) $(TGT_HOST_RUNS) $(TGT_DIR)/m4/neg_heap.o \
              $(TGT_DIR)/m4/neg_float.o $(TGT_DIR)/m3/neg_float.o $(TGT_GEN_TOOLS) $(TGT_GEN_INC)

target-test: deps
	@$(MAKE) --no-print-directory target-build
	@BUILD=$(BUILD) sh tests/sh/target.sh

bench-insn: deps
	@$(MAKE) --no-print-directory target-build $(TGT_PLUGIN)
	@BUILD=$(BUILD) sh tests/target/tools/bench_insn.sh

# issue 14: the gymnast landings' instructions per step on Cortex-M4 and M3
# as CSV, cpu,model,insn_per_step_mean,insn_step_max_over_min
# (tests/target/tools/bench_insn_csv.sh); prints numbers, not a test
bench-insn-csv: deps
	@$(MAKE) --no-print-directory target-build $(TGT_PLUGIN)
	@BUILD=$(BUILD) sh tests/target/tools/bench_insn_csv.sh

# scenario registry: every "const lm_scenario LM_SCENARIO(id)" line of tests/target/scn_*.c
$(TGT_REGISTRY): $(TGT_SCN_SRC) tests/target/target.mk
	@mkdir -p $(dir $@)
	@ids=$$(sed -n 's/^const lm_scenario LM_SCENARIO(\([A-Za-z0-9_]*\)).*/\1/p' $(TGT_SCN_SRC) /dev/null); \
	{ echo '/* generated by tests/target/target.mk from tests/target/scn_*.c -- do not edit */'; \
	  echo '#include "tests/target/scenario.h"'; \
	  for i in $$ids; do echo "extern const lm_scenario lm_scn_$$i;"; done; \
	  echo 'const lm_scenario *const lm_scenarios[] = {'; \
	  for i in $$ids; do echo "    &lm_scn_$$i,"; done; \
	  echo '    0'; echo '};'; } > $@.tmp && mv $@.tmp $@

# model-constant generators: tests/target/tools/gen_X.c -> build/gen/target/gen_X.inc
$(TGT_DIR)/tools/gen_%: tests/target/tools/gen_%.c tests/target/tools/modelgen.c tests/target/fields.c $(TGT_HDRS) $(LIBS_MODEL)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(TGT_INC) tests/target/tools/gen_$*.c tests/target/tools/modelgen.c tests/target/fields.c \
	    $(LIBS_MODEL) $(LDLIBS) -o $@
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
$(TGT_DIR)/$(1)/neg_%.o: tests/target/tools/neg_%.c $(TGT_DIR)/$(1)/cflags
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
                 $(patsubst %.c,$(TGT_DIR)/host/$(1)/hosted/%.o,tests/target/tools/host_run.c tests/target/tools/modelgen.c) \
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
