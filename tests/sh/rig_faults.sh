#!/bin/sh
# tests/sh/rig_faults.sh — `landing rig` on bad timestamps and restarted
# counters, with outputs that fail or lag, and at the end of its input
# (issue 15 items 1, 2, 5, 8, 10). Trials are SYNTHETIC (tools/rig/rig-trial;
# the landing's touchdown is sample 400) or the stored data/trials/recorded ones.
. tests/sh/lib.inc
TRIAL=$BUILD/tools/rig-trial
D=$T_TMP
"$TRIAL" --landings 1 "$D/one.log" >/dev/null 2>&1
"$TRIAL" --landings 3 --td handspring --td-landings 2 "$D/t3.log" >/dev/null 2>&1

# ---- a bad stamp and a restarted counter in a landing (items 1, 2) --------------------
# sample 430's FP_FORCE (the 431st 100# line) stamped +100 s
awk '$3 ~ /^100#/ && ++n == 431 { t = substr($1, 2, 17) + 100; $1 = sprintf("(%.6f)", t) } { print }' \
    "$D/one.log" >"$D/stamp.log"
expect_status "a frame stamped +100 s in a landing: the rig runs" 0 "$LANDING" rig --offline "$D/stamp.log" \
    --profile handspring-emg --events "$D/stamp.ev"
expect_grep "+100 s: the landing is not aborted, its 100 samples run" "$D/stamp.ev" "landing 1 ended after 100 samples"
expect_grep "+100 s: reported at its line" "$D/stamp.ev" "stamp.log:[0-9]+: timestamp jump: frame 0x100 seq 174 sample 430"
expect_grep "+100 s: no samples missing" "$D/stamp.ev" "summary: input: 0 samples missing, 0 incomplete"
# the node restarts at sample 420, in the landing: its seq counts again from 0. Before it,
# seq is shifted by 152 (a node that had started at 152), so that seq goes back at the
# restart (60 -> 0): a restart to a higher seq cannot be told from lost samples (hal/README.md)
awk '$3 ~ /^1(00|01|10|11)#/ { k = int((substr($1, 2, 17) - 1700000000) * 1000 + 0.5);
         s = sprintf("%02X", k < 420 ? (k + 152) % 256 : (k - 420) % 256); $3 = substr($3, 1, 16) s substr($3, 19) }
     { print }' "$D/one.log" >"$D/restart.log"
expect_status "seq restarts in a landing: the rig runs" 0 "$LANDING" rig --offline "$D/restart.log" \
    --profile handspring-emg --events "$D/restart.ev" --pred-out "$D/restart-pred.log"
expect_grep "restart: reported and re-synchronised (sample 420 of the trial: index 572, the node began at 152)" "$D/restart.ev" "seq restart: .*seq went from 59 to 0 .*this is sample 572"
expect_grep "restart: the landing runs its 100 samples" "$D/restart.ev" "landing 1 ended after 100 samples"
expect_grep "restart: nothing lost or taken for a duplicate" "$D/restart.ev" "summary: input: 0 samples missing, 0 incomplete"
if grep -q "duplicate\|late frame" "$D/restart.ev"; then fail "restart: samples taken for duplicates"
else pass "restart: no duplicate or late frame"; fi

# ---- outputs that fail (item 5) -----------------------------------------------------------
expect_status "--pred-out on a full disk: exit 1" 1 "$LANDING" rig --offline "$D/one.log" --profile handspring-emg \
    --pred-out /dev/full --events /dev/null
expect_grep "--pred-out on a full disk: said so" "$T_TMP/err" "pred-out /dev/full: [0-9]+ write error\(s\), first: No space left"
expect_status "--events on a full disk: exit 1" 1 "$LANDING" rig --offline "$D/one.log" --profile handspring-emg \
    --events /dev/full
expect_grep "--events on a full disk: said so" "$T_TMP/err" "event log /dev/full could not be written"
expect_status "--record on a full disk: exit 1" 1 "$LANDING" rig --offline "$D/one.log" --profile handspring-emg \
    --record /dev/full --events /dev/null
expect_grep "--record on a full disk: said so" "$T_TMP/err" "recorder /dev/full: [0-9]+ write error"
# a 4-entry queue: offline waits for the disk (nothing lost); live, every loss is counted and noted
sed 's/^recorder_queue = .*/recorder_queue = 4 ; test: tiny on purpose/' data/rig/handspring-emg.ini >"$D/tinyq.ini"
expect_status "tiny queue, offline" 0 "$LANDING" rig --offline "$D/t3.log" --profile "$D/tinyq.ini" \
    --pred-out "$D/tq-off.log" --events "$D/tq-off.ev"
n_pred=$(grep -o 'PRED_GRF [0-9]*, PRED_INTERNAL [0-9]*, PRED_FORECAST [0-9]*' "$D/tq-off.ev" | awk '{ print $2 + $4 + $6 }' | tr -d ,)
n_file=$(grep -c '^(' "$D/tq-off.log")
if [ -n "$n_pred" ] && [ "$n_file" -eq "$n_pred" ] && grep -q ", 0 not in --pred-out" "$D/tq-off.ev"; then
    pass "tiny queue, offline: all $n_pred prediction frames in --pred-out"
else fail "tiny queue, offline: $n_file of $n_pred in the file" "$(grep 'summary: input' "$D/tq-off.ev")"; fi
expect_status "tiny queue, live replay" 0 "$LANDING" rig --replay "$D/t3.log" --profile "$D/tinyq.ini" \
    --pred-out "$D/tq-live.log" --events "$D/tq-live.ev" --no-mlock
n_pred=$(grep -o 'PRED_GRF [0-9]*, PRED_INTERNAL [0-9]*, PRED_FORECAST [0-9]*' "$D/tq-live.ev" | awk '{ print $2 + $4 + $6 }' | tr -d ,)
n_file=$(grep -c '^(' "$D/tq-live.log")
n_lost=$(grep -o '[0-9]* not in --pred-out' "$D/tq-live.ev" | awk '{ print $1 }')
n_noted=$(awk '/^RECORDER-OVERFLOW: lost/ { s += $3 } END { print s + 0 }' "$D/tq-live.log")
if [ -n "$n_lost" ] && [ $((n_file + n_lost)) -eq "$n_pred" ] && [ "$n_noted" -eq "$n_lost" ]; then
    pass "tiny queue, live: written $n_file + counted lost $n_lost = $n_pred sent, the losses noted in the file"
else fail "tiny queue, live: file $n_file, lost $n_lost, noted $n_noted, sent $n_pred"; fi

# ---- one time base in --record (item 8) -------------------------------------------------
expect_status "replay --record" 0 "$LANDING" rig --replay "$D/t3.log" --profile handspring-emg \
    --record "$D/rec.log" --events /dev/null --no-mlock
awk -v f="$(head -n 1 "$D/t3.log" | cut -c2-18)" -v l="$(tail -n 1 "$D/t3.log" | cut -c2-18)" '
    /^\(/ { t = substr($1, 2, 17) + 0; if (t < prev) back++; prev = t; if ($NF == "T" && (t < f - 0.001 || t > l + 0.001)) out++ }
    END { printf "%d %d\n", back, out }' "$D/rec.log" >"$D/rec.steps"
if [ "$(cat "$D/rec.steps")" = "0 0" ]; then pass "--record: no step back, every sent frame within the log's time"
else fail "--record: steps back and sent frames outside the log's time: $(cat "$D/rec.steps")"; fi

# ---- the end of the input in a landing (item 10) ---------------------------------------------
expect_status "a log ending in a landing" 0 "$LANDING" rig --offline data/trials/recorded/handspring.log \
    --profile handspring-ramps --events "$D/end.ev"
# the log's samples after the trigger sample (its sidecar's count minus the event log's touchdown sample)
td_s=$(sed -n 's/^landing 1: touchdown at sample \([0-9]*\) .*/\1/p' "$D/end.ev")
n_s=$(sed -n 's/^samples = \([0-9]*\) .*/\1/p' data/trials/recorded/handspring.log.ini)
expect_grep "a log ending in a landing: the landing gets its line" "$D/end.ev" \
    "landing 1 ended with the input after $((${n_s:-0} - ${td_s:-0})) samples"
# ---- a directory as the profile (item 10: it said "out of memory") -----------------------
expect_status "a directory as the profile: exit 1" 1 "$LANDING" rig --offline data/trials/recorded/handspring.log --profile /tmp
expect_grep "a directory as the profile: named as one" "$T_TMP/err" "^/tmp: error: is a directory, not a data file"
if grep -q "out of memory" "$T_TMP/err"; then fail "a directory as the profile: 'out of memory'"
else pass "a directory as the profile: not 'out of memory'"; fi
finish
