# tests/fuzz/fuzz.mk — libFuzzer targets (tests/fuzz/fuzz_*.c).
#   make fuzz          every target for FUZZ_SECONDS (default 30) each;
#                      FUZZ_SECONDS=300 for the long runs (tests/fuzz/run.sh)
FUZZ_SECONDS ?= 30
FUZZ_CC      ?= clang
FUZZ_TARGETS := candump dbc decode c3d
FUZZ_FLAGS   := -std=c99 -g -O1 -D_DEFAULT_SOURCE -I. -fsanitize=fuzzer,address,undefined \
                -fno-sanitize-recover=undefined

.PHONY: fuzz

# the C3D reader: host/io with the model-layer helpers it takes (numtext, series)
FUZZ_IO_SRC := $(IO_SRC) host/model/numtext.c host/model/series.c
$(BUILD)/fuzz/fuzz_c3d: tests/fuzz/fuzz_c3d.c $(FUZZ_IO_SRC) $(HAL_SRC) $(wildcard host/io/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(FUZZ_IO_SRC) $(filter-out hal/can_socketcan.c,$(HAL_SRC)) -lm -lpthread -o $@

$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(HAL_SRC) $(wildcard hal/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $< $(filter-out hal/can_socketcan.c,$(HAL_SRC)) -lm -lpthread -o $@

fuzz:
	@sh tools/deps.sh fuzz
	@$(MAKE) --no-print-directory $(FUZZ_TARGETS:%=$(BUILD)/fuzz/fuzz_%)
	@BUILD=$(BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) sh tests/fuzz/run.sh $(FUZZ_TARGETS)
