# Landing-rig simulation core — top-level build.
#
#   make               the layer archives and build/landing
#   make test          build and run every test; ends "N passed, N failed"
#   make check         static analysis (cppcheck + MISRA report, gcc -fanalyzer)
#                      and the unit tests under ASan+UBSan
#   make layers        the dependency rule (host/README.md): fails on an
#                      include or a symbol that points the wrong way
#   make reproduce     the main job: build/landing reproduce
#   WERROR=1           turn warnings into errors (CI sets it)
#
# The tree is built in layers, bottom first; each folder is one archive in
# build/lib/, and the archives are linked top first, so a layer can only use
# the layers below it (tools/layers.sh checks includes and symbols):
#
#   core  hal  host/model  host/opt  host/plot  host/ch3  host/reproduce
#   host/diagnose  host/rig  host/io  host/cli
#
# The core (core/*.c but fx.c) is compiled twice: fixed point (the product,
# suffix _q) and double (the reference, -DLM_REAL_DOUBLE, suffix _d). The
# bridges of host/model that build core models (MODEL_BRIDGE_SRC) are
# compiled twice as well. Each fragment next to what it builds adds its
# own targets (include list at the end).

CC      ?= cc
BUILD   ?= build
OPT     ?= -O2 -g
WARN    := -Wall -Wextra -pedantic -Wshadow -Wstrict-prototypes -Wformat=2 -Wvla
ifeq ($(WERROR),1)
WARN    += -Werror
endif
CSTD    := -std=c99
# -I.: every include names its file from the top of the tree ("host/model/ini.h"),
# or from the including file's folder for a neighbour
CFLAGS_BASE := $(CSTD) $(WARN) $(OPT) -D_DEFAULT_SOURCE -I. $(EXTRA_CFLAGS)
LDLIBS  := -lm -lpthread
LIBDIR  := $(BUILD)/lib

# ---- sources per layer --------------------------------------------------------
CORE_ONCE_SRC    := core/fx.c
CORE_TWICE_SRC   := $(filter-out $(CORE_ONCE_SRC),$(wildcard core/*.c))
HAL_SRC          := $(wildcard hal/*.c)
MODEL_BRIDGE_SRC := $(addprefix host/model/,gm_build.c gm_build_extra.c gm_run.c drop_run.c \
                      drop_invariants.c plate_record.c touchdown.c)
MODEL_ONCE_SRC   := $(filter-out $(MODEL_BRIDGE_SRC),$(wildcard host/model/*.c))
OPT_SRC          := $(wildcard host/opt/*.c)
PLOT_SRC         := $(wildcard host/plot/*.c)
CH3_SRC          := $(wildcard host/ch3/*.c)
REPRO_SRC        := $(wildcard host/reproduce/*.c)
DIAG_SRC         := $(wildcard host/diagnose/*.c host/diagnose/effects/*.c)
RIG_SRC          := $(wildcard host/rig/*.c)
IO_SRC           := $(wildcard host/io/*.c)
CLI_SRC          := $(filter-out host/cli/main.c,$(wildcard host/cli/*.c))
DATA_FILES       := $(sort $(filter-out data/trials/recorded/%,$(wildcard data/*/*.ini data/*/*/*.ini)))

once = $(1:%.c=$(BUILD)/obj/1/%.o)
LIB_CORE      := $(LIBDIR)/libcore.a
LIB_HAL       := $(LIBDIR)/libhal.a
LIB_MODEL     := $(LIBDIR)/libmodel.a
LIB_OPT       := $(LIBDIR)/libopt.a
LIB_PLOT      := $(LIBDIR)/libplot.a
LIB_CH3       := $(LIBDIR)/libch3.a
LIB_REPRO     := $(LIBDIR)/libreproduce.a
LIB_DIAG      := $(LIBDIR)/libdiagnose.a
LIB_RIG       := $(LIBDIR)/librig.a
LIB_IO        := $(LIBDIR)/libio.a
LIB_CLI       := $(LIBDIR)/libcli.a
MAIN_OBJ      := $(call once,host/cli/main.c)

$(LIB_CORE):  $(call once,$(CORE_ONCE_SRC)) $(CORE_TWICE_SRC:%.c=$(BUILD)/obj/q/%.o) \
              $(CORE_TWICE_SRC:%.c=$(BUILD)/obj/d/%.o)
# the core at -O3 (issue 14; core/README.md, "Cost of a step"): measured
# 2 % (fixed) and 4 % (double) fewer instructions per step than -O2; its
# results are bit-identical at every level (tests/sh/target.sh runs -O0,
# -O2, -O3 and clang). The harness around it stays at $(OPT).
CORE_OBJ := $(call once,$(CORE_ONCE_SRC)) $(CORE_TWICE_SRC:%.c=$(BUILD)/obj/q/%.o) \
            $(CORE_TWICE_SRC:%.c=$(BUILD)/obj/d/%.o)
$(CORE_OBJ): CFLAGS_BASE += $(OPT_CORE)
OPT_CORE ?= -O3
$(LIB_HAL):   $(call once,$(HAL_SRC))
$(LIB_MODEL): $(call once,$(MODEL_ONCE_SRC)) $(MODEL_BRIDGE_SRC:%.c=$(BUILD)/obj/q/%.o) \
              $(MODEL_BRIDGE_SRC:%.c=$(BUILD)/obj/d/%.o) $(BUILD)/obj/gen/embedded_data.o
$(LIB_OPT):   $(call once,$(OPT_SRC))
$(LIB_PLOT):  $(call once,$(PLOT_SRC))
$(LIB_CH3):   $(call once,$(CH3_SRC))
$(LIB_REPRO): $(call once,$(REPRO_SRC))
$(LIB_DIAG):  $(call once,$(DIAG_SRC))
$(LIB_RIG):   $(call once,$(RIG_SRC))
$(LIB_IO):    $(call once,$(IO_SRC))
$(LIB_CLI):   $(call once,$(CLI_SRC))

# link order: top layer first (a static archive only resolves what the
# objects before it ask for). LIBS_MODEL is what a program that only runs
# models needs; LIBS is everything.
LIBS_MODEL := $(LIB_MODEL) $(LIB_CORE)
LIBS       := $(LIB_CLI) $(LIB_RIG) $(LIB_IO) $(LIB_DIAG) $(LIB_REPRO) $(LIB_CH3) $(LIB_PLOT) $(LIB_OPT) \
              $(LIB_MODEL) $(LIB_HAL) $(LIB_CORE)

TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)

.PHONY: all test test-unit check reproduce clean deps layers
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:

.DEFAULT_GOAL := all
all: $(BUILD)/landing $(LIBS)

$(BUILD)/obj/1/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP -c $< -o $@

$(BUILD)/obj/q/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -MMD -MP -c $< -o $@

$(BUILD)/obj/d/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -DLM_REAL_DOUBLE -MMD -MP -c $< -o $@

$(LIBDIR)/%.a:
	@mkdir -p $(dir $@)
	@rm -f $@
	ar rcs $@ $^

# data/ embedded at build time (host/model/data_src.c reads it)
$(BUILD)/tools/embed: tools/embed.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $< -o $@

$(BUILD)/gen/embedded_data.c: $(BUILD)/tools/embed $(DATA_FILES)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/embed $@ $(DATA_FILES)

$(BUILD)/obj/gen/embedded_data.o: $(BUILD)/gen/embedded_data.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) -Wno-overlength-strings -c $< -o $@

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

# the dependency rule: includes of the sources, symbols of the archives
layers: $(LIBS)
	@BUILD=$(BUILD) sh tools/layers.sh

# the main job: report in reproduce-out/ (REPRO_ARGS for more, e.g. --evals 9000)
reproduce: all
	$(BUILD)/landing reproduce $(REPRO_ARGS)

check: deps
	@sh tools/check.sh

clean:
	rm -rf build

-include $(shell find $(BUILD)/obj $(BUILD)/tests -name '*.d' 2>/dev/null)

# ---- fragments, each next to what it builds -----------------------------------
include hal/hal.mk
include tools/vcan/vcan.mk
include host/rig/rig.mk
include host/diagnose/diagnose.mk
include tests/target/target.mk
include tests/fuzz/fuzz.mk
include tools/mujoco/mujoco.mk
include tools/programs/programs.mk
