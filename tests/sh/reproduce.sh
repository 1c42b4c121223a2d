#!/bin/sh
# tests/sh/reproduce.sh — `landing reproduce --quick` (the whole pipeline with
# small optimisation budgets): exit codes, every table heading, findings.csv,
# figures; usage and output errors.
. "$(dirname "$0")/lib.inc"

out="$T_TMP/r"
expect_status "reproduce --quick exits 0" 0 "$LANDING" reproduce --quick --opensim --out "$out"
n_os=$(ls "$out"/opensim/*.mot 2>/dev/null | wc -l)
if [ "$n_os" -eq 48 ]; then pass "reproduce --opensim: 48 .mot files (4 landings x 3 models x kinematics + loads, at Appendix K and fitted)"
else fail "reproduce --opensim: .mot files" "$n_os"; fi
if out_os=$(/usr/bin/python3 tests/sh/opensim/storage_check.py "$out/opensim/tsukahara_model2_kinematics.mot" --in-degrees yes \
    --csv "$out/opensim/tsukahara_model2_kinematics.csv" 2>&1); then pass "reproduce --opensim: a kinematics .mot parses ($out_os)"
else fail "reproduce --opensim: storage check" "$out_os"; fi
# every landing's loads, at Appendix K and fitted: the storage reader accepts them, and their
# largest ground_force_vy is the report's Appendix K table's peak vertical GRF ("ours at
# Appendix K" and "ours fitted", printed to 4 significant digits)
bad_os=""; n_cmp=0
for tr in back-somersault:Back front-somersault:Front handspring:Handspring tsukahara:Tsukahara; do
    tn=${tr%%:*}; label=${tr#*:}
    for m in 1 2 3; do
        row=$(awk -v h="$label" -v m="$m" 'index($0, "**" h) == 1 && index($0, "model " m "**") { f = 1 }
                  f && /^\| peak vertical GRF \(N\) \|/ { print; exit }' "$out/report.md")
        set -- $(echo "$row" | awk -F'|' '{ gsub(/ /, ""); print $5, $6 }')
        for w in "grf:$1" "fitted_grf:$2"; do
            f="$out/opensim/${tn}_model${m}_${w%%:*}.mot"; want=${w#*:}
            if ! chk=$(/usr/bin/python3 tests/sh/opensim/storage_check.py "$f" --in-degrees no --csv "${f%.mot}.csv" 2>&1); then
                bad_os="$bad_os ${f##*/}: $chk;"; continue; fi
            vy=$(echo "$chk" | cut -d' ' -f5)
            if awk -v a="$vy" -v b="$want" 'BEGIN { exit !(b > 1000 && (a - b) / b < 5e-4 && (b - a) / b < 5e-4) }'
            then n_cmp=$((n_cmp + 1)); else bad_os="$bad_os ${f##*/}: peak $vy N, report '$want';"; fi
        done
    done
done
if [ -z "$bad_os" ] && [ "$n_cmp" -eq 24 ]; then pass "reproduce --opensim: all 24 loads files parse and peak where the report's Appendix K says (at K and fitted)"
else fail "reproduce --opensim: loads files against the report" "$n_cmp of 24 agree;$bad_os"; fi
cp "$T_TMP/out" "$T_TMP/summary"
expect_grep "one-screen summary names the report" "$T_TMP/summary" "Report: .*report.md"
expect_grep "summary lists the findings" "$T_TMP/summary" "\(e\) joint reaction forces"

for t in 5.1 5.2 5.3 5.4 5.5 5.6 5.7 5.8 6.1 6.2 6.3 6.4 6.5; do
    expect_grep "report has Table $t" "$out/report.md" "^### Table $t "
done
if grep -q "^### Table 3\." "$out/report.md"; then
    for n in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19; do
        expect_grep "report has Table 3.$n" "$out/report.md" "^### Table 3\.$n "
    done
fi
# section 3.7.1 redone by simulated annealing: the force-and-time fit must land on
# the thesis's k, r (a fit from the middle of wide bounds, so it can fail), and the
# all-three fit must beat the thesis's values on its own objective
expect_grep "report has the model 1 SA refit" "$out/report.md" "^### Model 1 refitted by simulated annealing"
row=$(grep '^| ours: force and time only |' "$out/report.md")
k=$(echo "$row" | cut -d'|' -f3 | tr -d ' ')
r=$(echo "$row" | cut -d'|' -f4 | tr -d ' ')
if [ -n "$k" ] && awk -v k="$k" -v r="$r" 'BEGIN { exit !(k / 84183.6 > 0.98 && k / 84183.6 < 1.02 && r / 5700 > 0.98 && r / 5700 < 1.02) }'; then
    pass "SA force-and-time refit recovers the thesis's k, r within 2 % (k $k, r $r)"
else fail "SA force-and-time refit recovers the thesis's k, r" "row: $row"; fi
row=$(grep '^| ours: force, time and deformation |' "$out/report.md")
fo=$(echo "$row" | cut -d'|' -f7 | tr -d ' ')
ft=$(echo "$row" | cut -d'|' -f8 | tr -d ' ')
if [ -n "$fo" ] && awk -v a="$fo" -v b="$ft" 'BEGIN { exit !(a < b) }'; then pass "SA all-three refit beats the thesis's k, r on its objective ($fo < $ft)"
else fail "SA all-three refit objective" "row: $row"; fi
expect_grep "report says the quick fits are not converged" "$out/report.md" "NOT converged"
if grep -qi "nan\|inf " "$out/report.md"; then fail "report has no nan/inf" "$(grep -in 'nan\|inf ' "$out/report.md" | head -3)"; else pass "report has no nan/inf"; fi

csv="$out/findings.csv"
if [ "$(head -n 1 "$csv")" = "finding,thesis,ours,reproduced" ]; then pass "findings.csv header"; else fail "findings.csv header" "$(head -n 1 "$csv")"; fi
rows=$(tail -n +2 "$csv" | grep -c ',\(yes\|no\|partly\)$')
if [ "$rows" -eq 5 ]; then pass "findings.csv has 5 verdict rows"; else fail "findings.csv has 5 verdict rows" "got $rows"; fi

nsvg=0
for f in "$out"/*.svg; do
    [ -f "$f" ] || continue
    nsvg=$((nsvg + 1))
    if head -c 200 "$f" | grep -q "<svg" && tail -c 20 "$f" | grep -q "</svg>"; then :; else fail "svg $f well formed"; fi
    if grep -qi "nan\|inf\"" "$f"; then fail "svg $f has no nan"; fi
done
if [ "$nsvg" -ge 10 ]; then pass "at least 10 figures ($nsvg)"; else fail "at least 10 figures" "got $nsvg"; fi
n_linked=$(grep -c '^!\[.*\](.*\.svg)' "$out/report.md")
if [ "$n_linked" -eq "$nsvg" ]; then pass "every figure is linked from the report"; else fail "figures linked" "$n_linked of $nsvg"; fi

expect_status "reproduce: unknown option -> 2" 2 "$LANDING" reproduce --bogus
expect_status "reproduce: bad --evals -> 2" 2 "$LANDING" reproduce --evals 3
expect_status "reproduce: stray argument -> 2" 2 "$LANDING" reproduce extra
: > "$T_TMP/file"
expect_status "reproduce: output path is a file -> 1" 1 "$LANDING" reproduce --quick --out "$T_TMP/file"
expect_grep "reproduce: says why" "$T_TMP/err" "cannot create directory"
expect_status "reproduce --help -> 0" 0 "$LANDING" reproduce --help
finish
