#!/bin/sh
# `landing report-ch3`: every Chapter 3 table (3.1-3.19) with thesis | ours |
# difference, a readable SVG, and bad data reported file:line with no
# report written. Works on copies of data/ passed with --data.
. tests/sh/lib.inc

R="$T_TMP/report.md"
S="$T_TMP/ch3_drop.svg"
expect_status "report-ch3 --out --svg runs" 0 "$LANDING" report-ch3 --out "$R" --svg "$S"
n=0; missing=""
for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19; do
    if grep -q "^### Table 3\.$i — " "$R"; then n=$((n + 1)); else missing="$missing 3.$i"; fi
done
if [ "$n" -eq 19 ]; then pass "a '### Table 3.N — ' heading for N = 1..19"; else fail "headings" "missing:$missing"; fi
h=$(grep -c '^### Table ' "$R")
if [ "$h" -eq 19 ]; then pass "exactly 19 table headings"; else fail "exactly 19 table headings" "got $h"; fi
c=$(grep -c '^| trial | quantity | thesis | ours | difference | note |$' "$R")
if [ "$c" -eq 19 ]; then pass "every table has thesis | ours | difference"; else fail "column headers" "got $c"; fi
expect_grep "summary on stdout counts the tables" "$T_TMP/out" '^Chapter 3: 19 tables'
expect_grep "summary gives the model rows within tolerance" "$T_TMP/out" 'thesis model results vs ours: [0-9]+/[0-9]+ rows within tolerance'
expect_grep "every table states the fixed-vs-double difference" "$R" '^Fixed point vs double: worst'
expect_grep "a measured table says it has no model counterpart" "$R" '^ours: — \(measurement; no model counterpart'
expect_grep "Table 3.14 row reproduced within tolerance" "$R" '^\| 1541 \| peak force \(N\) \| 7085 \| [0-9.]+ \| [-+][0-9.]+ % \| ok \(within 1 %\) \|$'
if grep -qi 'nan\|inf ' "$R"; then fail "no NaN/inf in the report" "$(grep -i -m 3 'nan\|inf ' "$R")"; else pass "no NaN/inf in the report"; fi
if head -c 200 "$S" | grep -q '<svg' && grep -q '</svg>' "$S" && ! grep -qi 'nan' "$S"; then pass "the figure is a complete SVG without NaN";
else fail "the figure is a complete SVG without NaN" "$(head -c 200 "$S")"; fi
expect_grep "the figure draws the four models" "$S" 'model 4 \(ours\)'
expect_grep "the figure marks the measured peak" "$S" 'measured \(Table 3.2\)'
if command -v rsvg-convert >/dev/null 2>&1; then
    if rsvg-convert -o "$T_TMP/fig.png" "$S" 2>"$T_TMP/rsvg.err" && [ -s "$T_TMP/fig.png" ]; then pass "rsvg-convert renders the figure";
    else fail "rsvg-convert renders the figure" "$(cat "$T_TMP/rsvg.err")"; fi
fi
expect_status "report-ch3 to stdout runs" 0 "$LANDING" report-ch3
if cmp -s "$T_TMP/out" "$R"; then pass "stdout report equals the --out report"; else fail "stdout report equals the --out report"; fi
expect_grep "summary goes to stderr when the report is on stdout" "$T_TMP/err" '^Chapter 3: 19 tables'
expect_status "report-ch3 --trial 9999 (not a trial) fails" 1 "$LANDING" report-ch3 --out "$T_TMP/r2.md" --svg "$T_TMP/x.svg" --trial 9999
expect_grep "... naming the trial" "$T_TMP/err" "trial '9999' is not a vertical drop trial"

fresh() { rm -rf "$T_TMP/d" "$T_TMP/bad.md"; mkdir -p "$T_TMP/d"; cp -r data "$T_TMP/d/"; }
MS="$T_TMP/d/data/thesis/ch3-measured.ini"
TB="$T_TMP/d/data/thesis/ch3-tables.ini"
line_of() { grep -n -- "$2" "$1" | head -n 1 | cut -d: -f1; }
# bad_case NAME EXPECTED_REGEX  (the edit has been made by the caller)
bad_case() {
    "$LANDING" report-ch3 --data "$T_TMP/d" --out "$T_TMP/bad.md" >"$T_TMP/out" 2>"$T_TMP/err"
    rc=$?
    if [ "$rc" -eq 1 ] && grep -Eq "$2" "$T_TMP/err" && [ ! -e "$T_TMP/bad.md" ]; then pass "$1"
    elif [ "$rc" -gt 128 ]; then fail "$1" "crashed (signal $((rc - 128)))"
    elif [ -e "$T_TMP/bad.md" ]; then fail "$1" "a report was written despite the error"
    else fail "$1" "exit $rc, wanted 1 and /$2/" "$(head -c 600 "$T_TMP/err")"; fi
}

fresh
expect_status "pristine copy of data/ gives the same report" 0 "$LANDING" report-ch3 --data "$T_TMP/d" --out "$T_TMP/p.md"
if cmp -s "$T_TMP/p.md" "$R"; then pass "--data copy and embedded data agree"; else fail "--data copy and embedded data agree"; fi

fresh; n=$(line_of "$MS" 'video_mps2 = 238')
sed -i "${n}s/video_mps2 = 238 /video_mps2 = 23B /" "$MS"
bad_case "non-numeric measured value -> file:line" "ch3-measured.ini:$n: error: 'video_mps2' must be a number"

fresh; n=$(line_of "$MS" 'angle_deg = 65.1')
sed -i "${n}s/angle_deg = 65.1 /angel_deg = 65.1 /" "$MS"
bad_case "misspelt measured key -> file:line (and the missing one)" "ch3-measured.ini:$n: error: unknown key 'angel_deg'"

fresh; n=$(line_of "$MS" 'peak_force_n = 5593')
m=$(line_of "$TB" 'measured.peak_force_n = 5593')
sed -i "${n}s/peak_force_n = 5593 /peak_force_n = 5594 /" "$MS"
bad_case "a measured value that disagrees with ch3-tables.ini -> both file:line" \
    "ch3-measured.ini:$n: error: \[table.3.2.1031\] peak_force_n = 5594, but .*ch3-tables.ini:$m has"

fresh; n=$(line_of "$MS" 'max_vertical_m = 0.08')
sed -i "${n}s/max_vertical_m = 0.08 /max_vertical_m = 8 /" "$MS"
bad_case "out-of-range deformation -> file:line" "ch3-measured.ini:$n: error: 'max_vertical_m' = 8 is out of range"

fresh; n=$(line_of "$TB" 'minus_10_pct = -1.2')
sed -i "${n}s/;.*//" "$TB"
bad_case "Table 3.19 value without a source -> file:line" "ch3-tables.ini:$n: error: value of 'minus_10_pct' has no source"

fresh; n=$(line_of "$TB" '^\[table.3.19.3\]')
sed -i "${n},$((n + 2))d" "$TB"
bad_case "Table 3.19 row missing -> named" "ch3-tables.ini: error: missing section \[table.3.19.3\] \(needed for 'plus_10_pct'\)"

fresh; n=$(line_of "$TB" 'trial = 1541')
sed -i "${n}s/trial = 1541 /trial = 1542 /" "$TB"
bad_case "sensitivity trial not in Table 3.1 -> file:line" "ch3-tables.ini:$n: error: Table 3.19 trial '1542' is not a trial of Table 3.1"

fresh; n=$(line_of "$MS" '^title = Oblique Impact Velocities')
sed -i "${n}d" "$MS"
bad_case "caption missing -> named" "ch3-measured.ini:[0-9]+: error: \[table.3.9\] is missing required key 'title'"

fresh; printf '\n[table.3.11.70x]\nstray_ms = 1 ; x\n' >>"$MS"; n=$(wc -l <"$MS")
bad_case "stray row with an unknown column -> file:line" "ch3-measured.ini:$n: error: unknown key 'stray_ms'"

fresh; rm "$MS"
bad_case "missing measured file -> named, no crash" "ch3-measured.ini: error: cannot open"

fresh; n=$(line_of "$TB" 'peak_force_n = 5797')
sed -i "${n}s/peak_force_n = 5797 /peak_force_n = 5797x /" "$TB"
bad_case "bad number in the model tables -> file:line" "ch3-tables.ini:$n: error: 'peak_force_n' must be a number"
finish
