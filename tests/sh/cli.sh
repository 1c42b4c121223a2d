#!/bin/sh
# CLI contract: --help exits 0, usage errors exit 2, and mat-tables meets
# the foundation issue's tolerances in its own --check.
. tests/sh/lib.inc

expect_status "landing --help exits 0" 0 "$LANDING" --help
expect_status "landing with no command exits 2" 2 "$LANDING"
expect_status "unknown command exits 2" 2 "$LANDING" no-such-command
for cmd in $("$LANDING" --help | awk '/^commands:/{on=1;next} on && /^  [a-z]/{print $1}'); do
    expect_status "landing $cmd --help exits 0" 0 "$LANDING" "$cmd" --help
    expect_grep "landing $cmd --help prints a usage line" "$T_TMP/out" "^usage: landing $cmd"
    expect_status "landing $cmd --bogus-option exits 2" 2 "$LANDING" "$cmd" --bogus-option
done
expect_status "mat-tables --format xml is a usage error" 2 "$LANDING" mat-tables --format xml
expect_status "mat-tables with a stray argument is a usage error" 2 "$LANDING" mat-tables stray

expect_status "mat-tables --check passes (tolerances of the foundation issue)" 0 "$LANDING" mat-tables --check
expect_status "mat-tables --format csv runs" 0 "$LANDING" mat-tables --format csv
if [ "$(head -n 1 "$T_TMP/out")" = "table,trial,quantity,thesis,ours,error_pct" ]; then
    pass "csv header is exact"; else fail "csv header is exact" "got: $(head -n 1 "$T_TMP/out")"; fi
rows=$(grep -cE '^3\.1[4-7],(1031|1272|1541|1841|2151),(peak_force_n|time_to_peak_s|max_deformation_m),' "$T_TMP/out")
if [ "$rows" -eq 60 ]; then pass "csv has 4 tables x 5 trials x 3 quantities"; else fail "csv row count" "got $rows rows, want 60"; fi
expect_grep "csv leaves thesis empty where the thesis has no value (3.16 time)" "$T_TMP/out" '^3\.16,1031,time_to_peak_s,,[0-9.]+,$'
expect_grep "csv notes the gravity assumption on stderr" "$T_TMP/err" 'WITHOUT gravity'
expect_grep "csv notes the 769 N term on stderr" "$T_TMP/err" '769 N'
expect_status "mat-tables markdown runs" 0 "$LANDING" mat-tables
expect_grep "markdown states the worst fixed/double difference" "$T_TMP/out" 'Worst relative difference'
expect_grep "markdown says Table 3.17 was computed WITH gravity" "$T_TMP/out" 'WITH gravity'
expect_grep "markdown has the FIG verdicts" "$T_TMP/out" '\| (passes|fails) \|'
expect_status "mat-tables --agreement runs" 0 "$LANDING" mat-tables --agreement
worst=$(awk -F, 'NR>1 && $1 ~ /^3\.1[4-7]$/ { if ($6+0 > w) w = $6+0 } END { printf "%.3e", w }' "$T_TMP/out")
if awk -v w="$worst" 'BEGIN { exit !(w + 0 <= 0.01) }'; then pass "fixed and double agree within 0.01 % on Tables 3.14-3.17 (worst $worst %)";
else fail "fixed/double agreement" "worst $worst %"; fi
finish
