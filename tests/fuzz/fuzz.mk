# tests/fuzz/fuzz.mk — libFuzzer targets (tests/fuzz/fuzz_*.c).
#   make fuzz          every target for FUZZ_SECONDS (default 30) each;
#                      FUZZ_SECONDS=300 for the long runs (tests/fuzz/run.sh)
# The HAL's targets link hal/*.c alone (the HAL needs only libc). The
# others (the data-file reader, model specs, the rig's profile and engine)
# link the layer archives of a second tree built with the fuzzer's
# compiler and instrumentation, $(BUILD)/fuzz/tree (the same Makefile,
# BUILD, CC and EXTRA_CFLAGS set for it).
FUZZ_SECONDS ?= 30
FUZZ_CC      ?= clang
FUZZ_HAL_TARGETS  := candump dbc decode
FUZZ_TREE_TARGETS := ini model_spec profile rig_engine
FUZZ_IO_TARGETS   := c3d text
FUZZ_TARGETS := $(FUZZ_HAL_TARGETS) $(FUZZ_TREE_TARGETS) $(FUZZ_IO_TARGETS)
FUZZ_SAN     := -fsanitize=address,undefined -fno-sanitize-recover=undefined
FUZZ_FLAGS   := -std=c99 -g -O1 -D_DEFAULT_SOURCE -I. -fsanitize=fuzzer $(FUZZ_SAN)
FUZZ_TREE    := $(BUILD)/fuzz/tree
FUZZ_LIBS    := $(patsubst $(BUILD)/%,$(FUZZ_TREE)/%,$(LIBS))

.PHONY: fuzz fuzz-tree

# the C3D reader and the text importer: host/io with the model-layer helpers it takes (numtext, series)
FUZZ_IO_SRC := $(IO_SRC) host/model/numtext.c host/model/series.c
$(FUZZ_IO_TARGETS:%=$(BUILD)/fuzz/fuzz_%): $(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_quiet.h $(FUZZ_IO_SRC) $(HAL_SRC) $(wildcard host/io/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(FUZZ_IO_SRC) $(filter-out hal/can_socketcan.c,$(HAL_SRC)) -lm -lpthread -o $@

$(FUZZ_HAL_TARGETS:%=$(BUILD)/fuzz/fuzz_%): $(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(filter-out hal/can_socketcan.c,$(HAL_SRC)) -lm -lpthread -o $@

# the instrumented tree (its own objects and archives; nothing of $(BUILD)'s is shared)
fuzz-tree:
	@$(MAKE) --no-print-directory BUILD=$(FUZZ_TREE) CC=$(FUZZ_CC) OPT="-g -O1" \
	    EXTRA_CFLAGS="-fsanitize=fuzzer-no-link $(FUZZ_SAN)" $(patsubst $(BUILD)/%,$(FUZZ_TREE)/%,$(LIBS))

$(FUZZ_TREE_TARGETS:%=$(BUILD)/fuzz/fuzz_%): $(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_quiet.h fuzz-tree
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(FUZZ_LIBS) -lm -lpthread -o $@

fuzz:
	@sh tools/deps.sh fuzz
	@$(MAKE) --no-print-directory $(FUZZ_TARGETS:%=$(BUILD)/fuzz/fuzz_%)
	@BUILD=$(BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) sh tests/fuzz/run.sh $(FUZZ_TARGETS)
