# mk/gm_target.mk — the gymnast landings on the Cortex-M target and in the
# host determinism variants (issue 3 items 7-8; target/README.md).
#
# Adds to the target block of the Makefile:
#   - the generator tools/target/gen_gm.c needs the whole harness (gm_load,
#     gm_touchdown_d, gm_build_q, gm_run_q), so it links all of $(LIBS), not
#     just libhost + libfx as the pattern rule does (this explicit rule
#     overrides that pattern for gen_gm only)
#   - one more host variant, clang -O3 with the native __int128 path
#     (clang-O3-portable already covers clang -O3 -DFX_PORTABLE_128)

$(TGT_DIR)/tools/gen_gm: tools/target/gen_gm.c tools/target/modelgen.c target/fields.c $(TGT_HDRS) $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_BASE) $(TGT_INC) tools/target/gen_gm.c tools/target/modelgen.c target/fields.c \
	    $(LIBS) $(LDLIBS) -o $@

TGT_HCC_clang-O3  := $(TGT_CLANG)
TGT_HOPT_clang-O3 := -O3
$(eval $(call TGT_HOST_RULES,clang-O3))
target-build: $(TGT_DIR)/host/clang-O3/host_run
target-build: $(BUILD)/landing
