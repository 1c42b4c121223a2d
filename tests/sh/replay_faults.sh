#!/bin/sh
# tests/sh/replay_faults.sh — `landing replay` when its output fails, when it is
# stopped, and on logs whose numbers would make nonsense of the summary
# (issue 15 items 4, 5, 6, 9, 10). The trial is the stored SYNTHETIC
# data/trials/recorded/handspring.log, altered with awk.
. tests/sh/lib.inc
R=data/trials/recorded/handspring.log
D=$T_TMP

# ---- output failures (item 5) ----------------------------------------------------
"$LANDING" replay "$R" >/dev/full 2>"$D/full.err"
rc=$?
if [ $rc -eq 1 ] && grep -q "could not be written" "$D/full.err"; then pass "stdout on a full disk: exit 1, said so"
else fail "stdout on a full disk: exit $rc" "$(cat "$D/full.err")"; fi
expect_status "--csv on a full disk: exit 1" 1 "$LANDING" replay "$R" --csv /dev/full
expect_grep "--csv on a full disk: named" "$T_TMP/err" "/dev/full: write error"

# SIGTERM while a timed replay is reading (0.6 s of log): the summary, whole CSV rows
"$LANDING" replay "$R" --timed --csv "$D/term.csv" >"$D/term.out" 2>"$D/term.err" &
pid=$!
# the signal once rows are written (the handlers are set before the first row; a fixed
# 0.3 s could fall before that on a loaded machine): at most 10 s
i=0
while [ "$(cat "$D/term.csv" 2>/dev/null | wc -l)" -lt 2 ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 0 ] && grep -q "^stopped:  by a signal after [0-9]* frames" "$D/term.out" && grep -q "^conditions:" "$D/term.out"
then pass "SIGTERM: exit 0 with the summary of what was read"
else fail "SIGTERM: exit $rc" "$(head -c 400 "$D/term.out")" "$(cat "$D/term.err")"; fi
cols=$(head -n 1 "$D/term.csv" | awk -F, '{ print NF }')
if [ -s "$D/term.csv" ] && awk -F, -v n="$cols" 'NF != n { bad = 1 } END { exit bad }' "$D/term.csv" &&
    [ "$(tail -c 1 "$D/term.csv" | od -An -c | tr -d ' ')" = '\n' ]; then
    pass "SIGTERM: every CSV row whole ($(($(wc -l <"$D/term.csv") - 1)) rows of $cols fields)"
else fail "SIGTERM: a CSV row cut" "$(tail -n 2 "$D/term.csv")"; fi

# ---- the summary's numbers (item 6) ----------------------------------------------
# Fx's two bytes set to 0 in every FP_FORCE frame: the channel stays 0
awk '{ if ($3 ~ /^100#/) $3 = "100#0000" substr($3, 9); print }' "$R" >"$D/fx0.log"
expect_status "Fx always 0: replay reads it" 0 "$LANDING" replay "$D/fx0.log"
expect_grep "Fx always 0: said so" "$T_TMP/out" "^peak Fx:  0.0 N \(the channel stayed at 0"
if grep -E '[0-9]{7,}\.[0-9] ms' "$T_TMP/out"; then fail "Fx always 0: a time that is not one is printed"
else pass "Fx always 0: no absurd time in the summary"; fi
if grep -q "% MVC" "$T_TMP/out"; then fail "no --mvc-uv: a % MVC printed without an MVC"
else pass "no --mvc-uv: no % MVC"; fi
# every EMG channel 0: no envelope, and still no % MVC (it printed "= 0.0 % MVC")
awk '{ if ($3 ~ /^11[01]#/) $3 = substr($3, 1, 4) "000000000000" substr($3, 17); print }' "$R" >"$D/emg0.log"
expect_status "EMG all 0: replay reads it" 0 "$LANDING" replay "$D/emg0.log"
if grep -q "% MVC" "$T_TMP/out"; then fail "EMG all 0, no --mvc-uv: a % MVC printed" "$(grep MVC "$T_TMP/out" | head -n 2)"
else pass "EMG all 0, no --mvc-uv: no % MVC"; fi
expect_status "with --mvc-uv" 0 "$LANDING" replay "$R" --mvc-uv 500,400,300,600,450,400
expect_grep "with --mvc-uv: % MVC printed" "$T_TMP/out" "envelope peak .* % MVC at"
# the recording's peak Fz frame (the largest raw Fz, FP_FORCE bytes 4-5 little-endian; the
# replay of the unaltered log says when it is) set to full scale (0x7FFF)
"$LANDING" replay "$R" >"$D/orig.out" 2>&1
peak_ms=$(sed -n 's/^peak Fz: .* N at +\([0-9.]*\) ms from touchdown.*/\1/p' "$D/orig.out" | head -n 1)
peak_t=$(awk 'function h(c) { return index("0123456789ABCDEF", toupper(c)) - 1 }
    $3 ~ /^100#/ { d = substr($3, 5); v = (h(substr(d, 11, 1)) * 16 + h(substr(d, 12, 1))) * 256 + h(substr(d, 9, 1)) * 16 + h(substr(d, 10, 1))
                   if (v >= 32768) v -= 65536; if (n == 0 || v > best) { best = v; t = $1 }; n++ }
    END { print t }' "$R")
awk -v t="$peak_t" '$1 == t && $3 ~ /^100#/ { $3 = substr($3, 1, 12) "FF7F" substr($3, 17) } { print }' "$R" >"$D/sat.log"
expect_status "a saturated peak: replay reads it" 0 "$LANDING" replay "$D/sat.log"
expect_grep "a saturated peak: said to be saturated (at the unaltered peak's +$peak_ms ms)" "$T_TMP/out" \
    "^peak Fz:  1[0-9]{4}\.[0-9] N at \+$peak_ms ms from touchdown \(saturated"

# ---- times by seq (item 9) -------------------------------------------------------
# every line from sample 300 on stamped 10 s earlier
awk '{ if ($1 ~ /^\(/) { t = substr($1, 2, 17) + 0; if (t >= 1700000000.3) t -= 10; $1 = sprintf("(%.6f)", t) } print }' \
    "$R" >"$D/back.log"
# judged against the same replay of the unaltered log (the stored trials are regenerated
# when the model changes: no number of theirs is written here)
"$LANDING" replay "$R" >"$D/orig.out" 2>/dev/null
expect_status "a 10 s step back: replay reads it" 0 "$LANDING" replay "$D/back.log"
td_orig=$(grep '^touchdown:' "$D/orig.out")
if [ -n "$td_orig" ] && [ "$(grep '^touchdown:' "$T_TMP/out")" = "$td_orig" ] && grep -q ' at 0\.[0-9]* s from the first sample' "$D/orig.out"
then pass "a 10 s step back: touchdown where it is ($(echo "$td_orig" | cut -d'(' -f1)), not 9.5 s before the first sample"
else fail "a 10 s step back: touchdown moved" "unaltered: $td_orig" "stepped:   $(grep '^touchdown:' "$T_TMP/out")"; fi
expect_grep "a 10 s step back: reported" "$T_TMP/err" "timestamp jump: .*stepped -10.000"
pk_orig=$(grep '^peak Fz:' "$D/orig.out")
if [ -n "$pk_orig" ] && [ "$(grep '^peak Fz:' "$T_TMP/out")" = "$pk_orig" ]; then pass "a 10 s step back: peak Fz where it is ($pk_orig)"
else fail "a 10 s step back: peak Fz moved" "unaltered: $pk_orig" "stepped:   $(grep '^peak Fz:' "$T_TMP/out")"; fi

# ---- the same on a plate-only log (issue 16's merge into the same assembler) --------------
# EMG frames removed: a bad stamp and a seq restart still cost no sample
grep -v ' [^ ]* 11[01]#' "$R" >"$D/po.log"
"$LANDING" replay "$D/po.log" >"$D/po.out" 2>/dev/null
awk '$3 ~ /^100#/ && ++n == 431 { t = substr($1, 2, 17) + 100; $1 = sprintf("(%.6f)", t) } { print }' "$D/po.log" >"$D/po-stamp.log"
awk '$3 ~ /^10[01]#/ { k = int((substr($1, 2, 17) - 1700000000) * 1000 + 0.5);
         s = sprintf("%02X", k < 420 ? (k + 152) % 256 : (k - 420) % 256); $3 = substr($3, 1, 16) s substr($3, 19) }
     { print }' "$D/po.log" >"$D/po-restart.log"
for c in stamp restart; do
    "$LANDING" replay "$D/po-$c.log" >"$D/po-$c.out" 2>"$D/po-$c.err"
    if [ -n "$(grep '^samples:' "$D/po.out")" ] && grep -q '^samples:  [0-9]* ([0-9]* complete, 0 incomplete); 0 missing' "$D/po.out" &&
        [ "$(grep '^samples:' "$D/po-$c.out")" = "$(grep '^samples:' "$D/po.out")" ] &&
        [ "$(grep '^peak Fz:' "$D/po-$c.out")" = "$(grep '^peak Fz:' "$D/po.out")" ]; then
        pass "plate-only, $c: the samples and the peak of the unaltered log ($(grep '^samples:' "$D/po.out" | cut -d';' -f1))"
    else fail "plate-only, $c: samples or peak changed" "$(grep '^samples:' "$D/po.out")" "$(grep '^samples:' "$D/po-$c.out")"; fi
done
expect_grep "plate-only, stamp: reported at its line" "$D/po-stamp.err" "po-stamp.log:[0-9]+: timestamp jump: frame 0x100 seq 174 sample 430"
expect_grep "plate-only, restart: reported and re-synchronised" "$D/po-restart.err" "seq restart: .*seq went from 59 to 0 .*this is sample 572"

# ---- timed replay of a far-future stamp (item 4), a directory (item 10) --------------------
awk 'NR == 1000 { print "(9999999999.000000) synthetic 300#0100" } { print }' "$R" >"$D/far.log"
start=$(date +%s)
expect_status "a far-future stamp: timed replay finishes" 0 timeout 30 "$LANDING" replay "$D/far.log" --timed
took=$(($(date +%s) - start))
if [ $took -lt 20 ]; then pass "a far-future stamp: done in $took s (0.6 s of log), not stalled"
else fail "a far-future stamp: $took s"; fi
expect_grep "a far-future stamp: pacing says it did not wait" "$T_TMP/out" "^pacing:   2 step\(s\) of the log's time"
expect_status "a far-future stamp: rig --replay --timed finishes" 0 timeout 30 "$LANDING" rig --replay "$D/far.log" \
    --timed --profile handspring-ramps --events /dev/null --no-mlock
expect_status "a directory as the log: exit 1" 1 "$LANDING" replay /tmp
expect_grep "a directory as the log: said so" "$T_TMP/err" "/tmp: Is a directory"
if grep -q "touchdown" "$T_TMP/err" "$T_TMP/out"; then fail "a directory as the log: a spurious 'no touchdown'"
else pass "a directory as the log: no spurious 'no touchdown'"; fi
finish
