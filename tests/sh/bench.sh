#!/bin/sh
# `landing bench`: its output contract (csv header, one row per model x
# number, NA without valgrind), and one real callgrind measurement. No
# timing is asserted (the speed column only has to be a positive number);
# the instruction counts are exact, so their max/min is checked against the
# deterministic-time bound of issue 3 (1.10) for the row measured here.
. tests/sh/lib.inc

HEADER=model,number,sim_s_per_wall_s,insn_per_step,insn_step_max_over_min

expect_status "bench --format csv --no-callgrind runs" 0 "$LANDING" bench --format csv --repeats 1 --no-callgrind
if [ "$(head -n 1 "$T_TMP/out")" = "$HEADER" ]; then pass "bench csv header is exact"; else
    fail "bench csv header is exact" "got: $(head -n 1 "$T_TMP/out")"; fi
rows=$(tail -n +2 "$T_TMP/out" | cut -d, -f1,2 | tr '\n' ' ')
if [ "$rows" = "1,fixed 1,double 2,fixed 2,double 3,fixed 3,double " ]; then
    pass "one row per model 1..3 x fixed/double, in order"; else fail "rows per model x number" "got: $rows"; fi
bad=$(tail -n +2 "$T_TMP/out" | awk -F, '!($3 + 0 > 0) || $4 != "NA" || $5 != "NA"')
if [ -z "$bad" ]; then pass "speed is a positive number; insn columns NA with --no-callgrind"; else
    fail "speed positive, insn NA" "$bad"; fi
expect_grep "--no-callgrind says so on stderr" "$T_TMP/err" 'no-callgrind.*NA'

expect_status "bench without valgrind on PATH still runs" 0 env PATH=/nonexistent "$LANDING" bench --format csv \
    --repeats 1 --model 1 --number double
expect_grep "without valgrind: NA in the insn columns" "$T_TMP/out" '^1,double,[0-9.]+,NA,NA$'
expect_grep "without valgrind: stderr says why" "$T_TMP/err" 'valgrind not found'

expect_status "bench --format xml is a usage error" 2 "$LANDING" bench --format xml
expect_status "bench --repeats 0 is a usage error" 2 "$LANDING" bench --repeats 0
expect_status "bench --model 4 is a usage error" 2 "$LANDING" bench --model 4
expect_status "bench --help" 0 "$LANDING" bench --help
expect_grep "bench --help names the source of each number" "$T_TMP/out" 'bench-insn'

if nm "$LANDING" 2>/dev/null | grep -q '__asan_init'; then
    # `make check` builds with AddressSanitizer, which cannot run under valgrind
    echo "skip bench under callgrind: $LANDING is an AddressSanitizer build (not counted)"
elif command -v valgrind >/dev/null 2>&1; then
    expect_status "bench under callgrind (model 2, double)" 0 "$LANDING" bench --format csv --repeats 1 --model 2 \
        --number double
    row=$(sed -n '2p' "$T_TMP/out")
    if echo "$row" | awk -F, '{ exit !($1 == 2 && $2 == "double" && $4 + 0 > 1000 && $5 + 0 >= 1 && $5 + 0 <= 1.10) }'; then
        pass "callgrind row: Ir per step measured, max/min within 1.10 ($row)"
    else
        fail "callgrind row: Ir per step measured, max/min within 1.10" "got: $row" "$(head -c 600 "$T_TMP/err")"
    fi
    expect_status "bench text format (model 3, fixed)" 0 "$LANDING" bench --repeats 1 --model 3 --number fixed
    expect_grep "text names the repeats and the worst step" "$T_TMP/out" 'best of 1 runs'
    # four landings of 0.1 s at the data's model-3 step
    steps=$(sed -n 's/^dt_s.model3 *= *\([0-9.e-]*\).*/\1/p' data/gymnast/model.ini | awk '{ printf "%d", 4 * 0.1 / $1 + 0.5 }')
    expect_grep "text row for model 3 fixed with the worst step ($steps steps)" "$T_TMP/out" "^3 +fixed +$steps .* step [0-9]+ \\([0-9]+\\); min: "
else
    fail "valgrind installed (tools/deps.sh installs it)"
fi
finish
