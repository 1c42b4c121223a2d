#!/bin/sh
# tests/sh/layers.sh — the dependency rule (tools/layers.sh) on the tree as
# it is, and on copies of it in which one wrong-way dependency is planted:
# an include, a symbol, a second clock reader, a second number parser. Each
# planted copy must fail, naming what was planted; the real tree must pass.
. tests/sh/lib.inc

# the real tree
expect_status "make layers: the tree keeps the rule" 0 sh tools/layers.sh
cp "$T_TMP/out" "$T_TMP/real.txt"
expect_grep "... includes checked" "$T_TMP/real.txt" '^ok   includes: every include of [0-9]+ files'
n_lib=$(ls "$BUILD"/lib/lib*.a | wc -l)
expect_grep "... symbols checked (all $n_lib archives)" "$T_TMP/real.txt" "^ok   symbols: every symbol taken across the $n_lib archives"
if [ "$n_lib" -ge 11 ]; then pass "... 11 layers built (core hal model opt plot ch3 reproduce diagnose rig io cli)"
else fail "archives built" "$n_lib"; fi

# a copy of the sources (only what the include and helper checks read)
copy_tree() {
    rm -rf "$T_TMP/tree"
    mkdir -p "$T_TMP/tree"
    git ls-files core hal host tests tools | grep -E '\.(c|h|inc)$' | cpio -pdm --quiet "$T_TMP/tree"
}

# planted wrong-way include: the core including the CLI
copy_tree
printf '#include "host/cli/cli.h"\n' >>"$T_TMP/tree/core/mat.c"
expect_status "an include from core/ up to host/cli fails" 1 sh tools/layers.sh --root "$T_TMP/tree" --no-symbols
expect_grep "... naming the file, line and layers" "$T_TMP/out" 'core/mat\.c:[0-9]+: core includes host/cli/cli\.h \(host/cli\)'

# planted sideways include between two analysis subsystems
copy_tree
printf '#include "host/reproduce/repro.h"\n' >>"$T_TMP/tree/host/diagnose/run.c"
expect_status "an include from host/diagnose into host/reproduce fails" 1 \
    sh tools/layers.sh --root "$T_TMP/tree" --no-symbols
expect_grep "... naming it" "$T_TMP/out" 'host/diagnose/run\.c:[0-9]+: host/diagnose includes host/reproduce/repro\.h'

# planted includes through ../ (resolved as the compiler does)
copy_tree
printf '#include "../rig/loop.h"\n' >>"$T_TMP/tree/host/model/gm_build.c"
expect_status "a relative include from host/model up to host/rig fails" 1 \
    sh tools/layers.sh --root "$T_TMP/tree" --no-symbols
expect_grep "... resolved to the real file" "$T_TMP/out" 'host/model/gm_build\.c:[0-9]+: host/model includes host/rig/loop\.h'

# planted second clock reader and second number parser
copy_tree
printf 'static long t(void){ struct timespec ts; clock_gettime(CLOCK_MONOTONIC, &ts); return ts.tv_sec; }\n' \
    >>"$T_TMP/tree/host/opt/progress.c"
printf 'static double n(const char *s){ return strtod(s, 0); }\n' >>"$T_TMP/tree/host/cli/cmd_bench.c"
expect_status "a second clock reader and a second strtod fail" 1 sh tools/layers.sh --root "$T_TMP/tree" --no-symbols
expect_grep "... the clock reader named" "$T_TMP/out" 'host/opt/progress\.c:[0-9]+:.*clock_gettime'
expect_grep "... the number parser named" "$T_TMP/out" 'host/cli/cmd_bench\.c:[0-9]+:.*strtod'

# planted second copy of the Newton bracket in the core
copy_tree
printf 'static int b(int next, int lo, int hi, int mid) { return ((next >= lo) && (next <= hi)) ? next : mid; }\n' \
    >>"$T_TMP/tree/core/linsolve.c"
expect_status "a second safeguarded Newton bracket in the core fails" 1 sh tools/layers.sh --root "$T_TMP/tree" --no-symbols
expect_grep "... naming it" "$T_TMP/out" 'core/linsolve\.c:[0-9]+:.*next : mid'

# planted wrong-way symbol: libmodel.a taking a function of the CLI
mkdir -p "$T_TMP/lib"
cp "$BUILD"/lib/lib*.a "$T_TMP/lib/"
printf 'int cmd_simulate(int argc, char **argv);\nint planted_up(void) { return cmd_simulate(0, 0); }\n' >"$T_TMP/up.c"
cc -c "$T_TMP/up.c" -o "$T_TMP/up.o"
ar rcs "$T_TMP/lib/libmodel.a" "$T_TMP/up.o"
expect_status "a symbol taken from a layer above fails" 1 sh tools/layers.sh --lib "$T_TMP/lib"
expect_grep "... naming the symbol and both layers" "$T_TMP/out" \
    'libmodel\.a \(host/model\) uses cmd_simulate, defined in host/cli'

# planted libc call in the core
cp "$BUILD"/lib/lib*.a "$T_TMP/lib/"
printf '#include <stdio.h>\nint planted_io(void) { return puts("x"); }\n' >"$T_TMP/io.c"
cc -c "$T_TMP/io.c" -o "$T_TMP/io.o"
ar rcs "$T_TMP/lib/libcore.a" "$T_TMP/io.o"
expect_status "a libc call in the core fails" 1 sh tools/layers.sh --lib "$T_TMP/lib"
expect_grep "... naming it" "$T_TMP/out" 'libcore\.a \(core\) uses puts'

finish
