# host/diagnose/diagnose.mk — the missing-effect workflow (host/diagnose/README.md)
#   make diag-selftest       the reduced hidden-effect matrix (2 cases a row),
#                            Markdown with the confusion matrix: build/diag/selftest.md
#   make diag-selftest-full  the full matrix (10 cases a row, every pair, 3 of
#                            each thesis case): build/diag/selftest-full.{md,csv}
#   make diag-selftest-independent       the alternate-form matrix (every form of the
#                            independent generator, host/diagnose/alt.h, one case each;
#                            make test runs it): build/diag/selftest-independent.{md,csv}
#   make diag-selftest-independent-full  10 cases a form: build/diag/selftest-independent-full.{md,csv}
#                            (both full targets: a line a finished case in build/diag/*.progress)
#   make diag-sizes          each effect's size against the noise floor over its
#                            self-test range: build/diag/effect-sizes.md
#   make diag-sizes-independent  the same for the generator's forms:
#                            build/diag/effect-sizes-independent.md
#   make diag-demo           the thesis's own case (section 5.2.2): three SYNTHETIC
#                            landings made with the force-plate ankle strength (255 N m)
#                            diagnosed against a base with the one-leg value (138 N m):
#                            build/diag/demo/report.md (+ SVGs, extended.ini)
# `make test` runs tests/test_diag_*.c and tests/sh/diag.sh (one case a row).
# Runs are niced: the machine's cores are shared.
DIAG_DIR := $(BUILD)/diag
DIAG_THREADS ?= 2

.PHONY: diag-selftest diag-selftest-full diag-selftest-independent diag-selftest-independent-full diag-sizes \
    diag-sizes-independent diag-demo

diag-selftest: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --self-test --threads $(DIAG_THREADS) > $(DIAG_DIR)/selftest.md; \
	    rc=$$?; cat $(DIAG_DIR)/selftest.md; exit $$rc

diag-selftest-full: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --self-test --full --threads $(DIAG_THREADS) --progress \
	    > $(DIAG_DIR)/selftest-full.md 2> $(DIAG_DIR)/selftest-full.progress; \
	    rc=$$?; sed -n '1,/^$$/p' $(DIAG_DIR)/selftest-full.md > $(DIAG_DIR)/selftest-full.csv; \
	    cat $(DIAG_DIR)/selftest-full.md; exit $$rc

diag-selftest-independent: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --self-test --independent --cases 1 --threads $(DIAG_THREADS) \
	    > $(DIAG_DIR)/selftest-independent.md; \
	    rc=$$?; sed -n '1,/^$$/p' $(DIAG_DIR)/selftest-independent.md > $(DIAG_DIR)/selftest-independent.csv; \
	    cat $(DIAG_DIR)/selftest-independent.md; exit $$rc

diag-selftest-independent-full: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --self-test --independent --full --threads $(DIAG_THREADS) --progress \
	    > $(DIAG_DIR)/selftest-independent-full.md 2> $(DIAG_DIR)/selftest-independent-full.progress; \
	    rc=$$?; sed -n '1,/^$$/p' $(DIAG_DIR)/selftest-independent-full.md > $(DIAG_DIR)/selftest-independent-full.csv; \
	    cat $(DIAG_DIR)/selftest-independent-full.md; exit $$rc

diag-sizes-independent: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --effect-sizes --independent --threads $(DIAG_THREADS) \
	    2>/dev/null | tee $(DIAG_DIR)/effect-sizes-independent.md

diag-sizes: all
	@mkdir -p $(DIAG_DIR)
	nice $(BUILD)/landing diagnose --effect-sizes --threads $(DIAG_THREADS) | tee $(DIAG_DIR)/effect-sizes.md

diag-demo: all
	@mkdir -p $(DIAG_DIR)/demo
	for t in back-somersault front-somersault handspring; do \
	    $(BUILD)/landing synth --out $(DIAG_DIR)/demo/$$t.log --trial $$t --wobble no --model 3 \
	        --seed 7 >/dev/null || exit 1; \
	done
	printf '[spec]\nkind = landing ; demo\ntrial = back-somersault ; demo\nmodel = 3 ; demo\nwobble = no ; demo\n\n[override]\nmuscle.ankle_ext.t0_nm = 138 ; Table 4.10 (the one-leg value section 5.2.2 replaced)\n' > $(DIAG_DIR)/demo/base.ini
	nice $(BUILD)/landing diagnose --base $(DIAG_DIR)/demo/base.ini --out $(DIAG_DIR)/demo --threads $(DIAG_THREADS) \
	    $(foreach t,back-somersault front-somersault handspring,--trial $(DIAG_DIR)/demo/$(t).log) > $(DIAG_DIR)/demo/report.md
	@echo "wrote $(DIAG_DIR)/demo/report.md"
