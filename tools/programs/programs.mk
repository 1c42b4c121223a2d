# tools/programs/programs.mk — `make bench-programs` (issue 14): the whole
# programs' exact x86-64 instruction counts, load-independent (wall time on
# a shared host drifts), as CSV program,insn_total,qemu_wall_s
# (tools/programs/bench_programs.sh). qemu-x86_64 (Debian's qemu-user) runs
# the program with the project's TCG plugin (tools/qemu-plugin/insn_count.c)
# counting every guest instruction; a test tool, never a product dependency:
# this target alone installs it (tools/deps.sh programs).
.PHONY: bench-programs
bench-programs:
	@sh tools/deps.sh programs
	@$(MAKE) --no-print-directory $(BUILD)/landing $(TGT_PLUGIN)
	@BUILD=$(BUILD) PLUGIN=$(TGT_PLUGIN) sh tools/programs/bench_programs.sh
