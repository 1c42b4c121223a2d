#!/bin/sh
# tests/sh/rig_cli.sh — `landing rig` and `landing bench-rig` on this host
# (replay and loopback backends; the vcan tests are tests/sh/vcan_rig.sh).
# All trials are SYNTHETIC (tools/rig/rig-trial, sidecar .txt says so).
#   - determinism: the offline run twice gives byte-identical files; the live
#     loop on the replayed log (as fast as it reads, and at the log's pace)
#     sends the same prediction frames bit for bit
#   - forecast accuracy on four vaults (acceptance: peak VGRF forecast 10 ms
#     after touchdown within 10 % of the model's own final peak; 5 and 20 ms
#     reported)
#   - faults: gaps, missing / duplicated / late frames, a burst, an error
#     frame, a saturated channel, arithmetic saturation, recorder overflow,
#     SIGTERM: each counted, in the event log with its location, and in
#     RIG_STATUS (read back from the recorder's log)
#   - usage errors and bench-rig's CSV
. tests/sh/lib.inc
TRIAL=$BUILD/tools/rig-trial
CHECKER=$BUILD/tools/rig-check
D=$T_TMP
val() { grep "^$1=" "$2" | head -n 1 | cut -d= -f2; }

# ---- determinism ---------------------------------------------------------------
"$TRIAL" --landings 3 --td handspring --td-landings 2 --td-v-down 5.5 --cmd 2300:4:3 "$D/t3.log" >/dev/null 2>&1
expect_status "offline run" 0 "$LANDING" rig --offline "$D/t3.log" --profile handspring-emg --pred-out "$D/off-a.log" \
    --events "$D/off-a.ev"
"$LANDING" rig --offline "$D/t3.log" --profile handspring-emg --pred-out "$D/off-b.log" --events /dev/null
if cmp -s "$D/off-a.log" "$D/off-b.log" && [ -s "$D/off-a.log" ]; then pass "offline twice: byte-identical prediction files"
else fail "offline twice: the files differ"; fi
"$CHECKER" stats "$D/off-a.log" >"$D/off-a.stats"
if [ "$(val landings "$D/off-a.stats")" = 3 ] && [ "$(val landing_lengths "$D/off-a.stats")" = "100,100,100" ]; then
    pass "offline: 3 landings of 100 PRED_GRF, consecutive seq"
else fail "offline: landings" "$(cat "$D/off-a.stats")"; fi
expect_grep "offline: landing 2 from its TD frames" "$D/off-a.ev" "landing 2: .*state from TD frames"
expect_grep "offline: RIG_CMD select 3 obeyed for landing 3" "$D/off-a.ev" "landing 3: .*trial 'front-somersault'"
expect_status "live, replay as fast as it reads" 0 "$LANDING" rig --replay "$D/t3.log" --profile handspring-emg \
    --record "$D/live-fast.log" --events /dev/null
expect_status "live fast: prediction frames bit-equal to offline" 0 "$CHECKER" compare "$D/live-fast.log" "$D/off-a.log"
expect_status "live, replay at the log's pace (3 s)" 0 "$LANDING" rig --replay "$D/t3.log" --timed \
    --profile handspring-emg --record "$D/live-timed.log" --events "$D/live-timed.ev"
expect_status "live timed: prediction frames bit-equal to offline" 0 "$CHECKER" compare "$D/live-timed.log" "$D/off-a.log"
"$CHECKER" stats "$D/live-timed.log" >"$D/live-timed.stats"
n=$(val rig_status "$D/live-timed.stats")
# judged against the run's own measured length, not a nominal 3 s: on a loaded machine
# the timed replay takes longer (RIG_STATUS every 100 ms of it, one at the start, one at the end)
wall=$(sed -n 's/.*summary: ran \([0-9.]*\) s (wall).*/\1/p' "$D/live-timed.ev")
if [ -n "$wall" ] && awk -v n="$n" -v w="$wall" 'BEGIN { e = w * 10 + 2; exit !(n >= 0.9 * e - 2 && n <= e + 1) }'; then
    pass "live timed: RIG_STATUS at 10 Hz ($n in $wall s)"
else fail "live timed: RIG_STATUS count $n in '$wall' s"; fi
expect_grep "live timed: memory locked (or why not) in the event log" "$D/live-timed.ev" "memory (locked|not locked)"

# ---- forecast accuracy (acceptance: 10 ms within 10 %) ---------------------------------
# four vaults (RIG_CMD 4 selects them in turn) x three EMG noise seeds = 12 landings
: >"$D/eval.csv"
for seed in 7 11 23; do
    "$TRIAL" --landings 4 --cmd 900:4:2 --cmd 1900:4:3 --cmd 2900:4:4 --seed $seed "$D/four-$seed.log" >/dev/null 2>&1
    "$LANDING" rig --offline "$D/four-$seed.log" --profile handspring-emg --forecast-eval 5,10,20 --events /dev/null |
        awk -F, -v s=$seed 'NR > 1 { print s "," $0 }' >>"$D/eval.csv"
done
echo "forecast accuracy (EMG-driven, SYNTHETIC trials; seed,landing,base_ms,forecast,at,final,at,error_pct,...):"
sed 's/^/  /' "$D/eval.csv"
awk -F, '{ e = $8 < 0 ? -$8 : $8; if (e > w[$3]) w[$3] = e; s[$3] += e; n[$3]++ }
     END { for (b in w) printf "  base %s ms: worst |error| %.2f %%, mean %.2f %% over %d landings\n", b, w[b], s[b] / n[b], n[b] }' \
    "$D/eval.csv" | sort -n -k2
rows=$(awk -F, '$3 == 10' "$D/eval.csv" | wc -l)
worst=$(awk -F, '$3 == 10 { e = $8 < 0 ? -$8 : $8; if (e > w) w = e } END { printf "%.2f", w + 0 }' "$D/eval.csv")
if [ "$rows" -eq 12 ] && awk -v w="$worst" 'BEGIN { exit !(w <= 10.0) }'; then
    pass "forecast: peak VGRF 10 ms after touchdown within 10 % in all 12 landings (worst $worst %)"
else fail "forecast: 10 ms rows $rows, worst error $worst %"; fi
if grep -q "^7,4,20," "$D/eval.csv" && grep -q "^23,3,5," "$D/eval.csv"; then pass "forecast: all four vaults evaluated"
else fail "forecast: landings missing from the evaluation"; fi

# ---- faults on a replayed log ----------------------------------------------------------
"$TRIAL" --landings 2 --gap 420:5 --drop 430 --drop 431:110 --dup 440 --late 450:111:20 --error-frame 460 \
    --saturate 470 --burst 1450:6 --gap 1460:80 "$D/faults.log" >/dev/null 2>&1
# offline: RIG_STATUS every 100 samples (the sample clock), so the test sees every state
expect_status "faults: the rig runs through them" 0 "$LANDING" rig --offline "$D/faults.log" --profile handspring-emg \
    --record "$D/faults-rec.log" --pred-out "$D/faults-off.log" --events "$D/faults.ev"
E=$D/faults.ev
expect_grep "faults: seq gap located (log, sample, seq)" "$E" "faults.log: seq gap seq 164 sample 420: no frames for samples 420..424"
expect_grep "faults: missing FP_FORCE located by line" "$E" "faults.log:[0-9]+: incomplete sample seq 174 sample 430: missing FP_FORCE"
expect_grep "faults: duplicate frame located" "$E" "faults.log:[0-9]+: duplicate frame: frame 0x100 seq 184 sample 440"
expect_grep "faults: late frame located" "$E" "faults.log:[0-9]+: late frame: frame 0x111 seq 194 sample 450"
expect_grep "faults: error frame located" "$E" "faults.log:[0-9]+: error frame: frame 0x004"
expect_grep "faults: saturated channel located" "$E" "saturated channel seq 214 sample 470"
expect_grep "faults: burst counted" "$E" "burst: [0-9]+ samples arrived less than 250 us apart"
expect_grep "faults: long gap aborts the landing" "$E" "80 samples missing from sample 1460 .*landing aborted"
expect_grep "faults: summary counts held samples" "$E" "summary: input: 85 samples missing, 3 incomplete, 5 held in landings, 1 bursts"
"$CHECKER" stats "$D/faults-rec.log" >"$D/faults.stats"
bits=$(val status_bits_or "$D/faults.stats")
want=$((0x01 | 0x02 | 0x04 | 0x80))
if [ $((bits & want)) -eq $want ]; then pass "faults: RIG_STATUS bits gap, frame error, bus error, timing ($bits)"
else fail "faults: RIG_STATUS bits $bits, wanted at least $want"; fi
if [ "$(val status_max_gaps "$D/faults.stats")" -eq 88 ]; then pass "faults: RIG_STATUS SampleGaps = 85 missing + 3 incomplete"
else fail "faults: RIG_STATUS SampleGaps $(val status_max_gaps "$D/faults.stats")"; fi
if [ "$(val held_frames "$D/faults.stats")" -eq 8 ] && [ "$(val landing_lengths "$D/faults.stats")" = "100,60" ]; then
    pass "faults: 8 PRED_GRF flagged held; the aborted landing stops at 60"
else fail "faults: held $(val held_frames "$D/faults.stats"), lengths $(val landing_lengths "$D/faults.stats")"; fi
if [ $(( $(val status_states "$D/faults.stats") & 16 )) -ne 0 ]; then pass "faults: RIG_STATUS shows the fault state (4)"
else fail "faults: no fault state in RIG_STATUS"; fi
"$LANDING" rig --replay "$D/faults.log" --profile handspring-emg --record "$D/faults-live.log" --events /dev/null
expect_status "faults: live and offline agree bit for bit on the damaged log" 0 "$CHECKER" compare "$D/faults-live.log" "$D/faults-off.log"

# arithmetic saturation: the trial's ramps run past the 0.1 s the model describes,
# with the ankle's plantarflexion stop damped as before issue 17 (0.5 N m s/deg) and
# model 3 at the 0.5 ms step it had before issue 12 (the foot's mode then at
# RK4's stability limit): the run diverges
# (landing simulate --trial handspring --model 3 --duration 0.3 --data "$D" saturates too)
sed -e 's/^landing_ms = .*/landing_ms = 300 ; test: past the 0.1 s the model describes/' \
    -e 's/^forecast_every = .*/forecast_every = 50 ; test/' data/rig/handspring-ramps.ini >"$D/long.ini"
mkdir -p "$D/data"
cp -r data/gymnast data/trials data/rig data/mat data/thesis data/can "$D/data/"
sed -i -e 's/^limit\.ankle\.c_max_nms_per_deg = .*/limit.ankle.c_max_nms_per_deg = 0.5 ; test: the damper before issue 17/' \
    -e 's/^dt_s\.model3 = .*/dt_s.model3 = 0.0005 ; test: the step before issue 12/' "$D/data/gymnast/model.ini"
"$TRIAL" --landings 1 "$D/one.log" >/dev/null 2>&1
expect_status "overflow: the rig keeps going" 0 "$LANDING" rig --offline "$D/one.log" --profile "$D/long.ini" \
    --data "$D" --record "$D/long-rec.log" --events "$D/long.ev"
expect_grep "overflow: reported in the event log" "$D/long.ev" "fixed-point saturation in the model .*frames flagged"
"$CHECKER" stats "$D/long-rec.log" >"$D/long.stats"
bits=$(val status_bits_or "$D/long.stats")
if [ "$(val overflow_frames "$D/long.stats")" -gt 0 ] && [ $((bits & 0x40)) -ne 0 ] && [ "$(val status_max_arith "$D/long.stats")" -gt 0 ]; then
    pass "overflow: PRED_GRF flagged, RIG_STATUS arithmetic bit and count ($(val overflow_frames "$D/long.stats") frames)"
else fail "overflow: frames $(val overflow_frames "$D/long.stats"), bits $bits, count $(val status_max_arith "$D/long.stats")"; fi

# recorder overflow: a 4-entry queue and a log read as fast as it goes
sed 's/^recorder_queue = .*/recorder_queue = 4 ; test: tiny on purpose/' data/rig/handspring-emg.ini >"$D/tinyq.ini"
"$LANDING" rig --replay "$D/t3.log" --profile "$D/tinyq.ini" --record "$D/tinyq-rec.log" --events "$D/tinyq.ev"
lost=$(grep -c "recorder overflow" "$D/tinyq.ev")
logged=$(grep -c '^(' "$D/tinyq-rec.log")
notes=$(grep -c '^RECORDER-OVERFLOW' "$D/tinyq-rec.log")
if [ "$lost" -gt 0 ] && [ "$notes" -gt 0 ]; then
    pass "recorder overflow: counted in the event log and noted in the recording ($notes notes, $logged frames kept)"
else fail "recorder overflow: event-log lines $lost, notes $notes, frames $logged"; fi

# SIGTERM in the middle of a landing (replayed at the log's pace)
"$LANDING" rig --replay "$D/one.log" --timed --profile handspring-emg --record "$D/term-rec.log" --events "$D/term.ev" &
pid=$!
n=0
while ! grep -q "landing 1: touchdown" "$D/term.ev" 2>/dev/null && [ $n -lt 100 ]; do
    sleep 0.05
    n=$((n + 1))
done
sleep 0.03 # into the landing
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 0 ]; then pass "SIGTERM: clean exit 0"; else fail "SIGTERM: exit $rc"; fi
expect_grep "SIGTERM: the event log ends with the summary" "$D/term.ev" "stopped by a signal; logs flushed and closed"
"$CHECKER" stats "$D/term-rec.log" >"$D/term.stats"
if [ "$(val bad_lines "$D/term.stats")" = 0 ] && [ "$(val pred_grf "$D/term.stats")" -gt 0 ] &&
    [ "$(tail -c 1 "$D/term-rec.log" | od -An -c | tr -d ' ')" = '\n' ]; then
    pass "SIGTERM: the recording is complete up to the stop ($(val pred_grf "$D/term.stats") PRED_GRF, whole lines)"
else fail "SIGTERM: recording" "$(cat "$D/term.stats")"; fi

# ---- usage and bench -------------------------------------------------------------------
expect_status "usage: no backend" 2 "$LANDING" rig --profile handspring-emg
expect_status "usage: two backends" 2 "$LANDING" rig --profile handspring-emg --offline "$D/one.log" --replay "$D/one.log"
expect_status "profile error: exit 1, nothing run" 1 "$LANDING" rig --profile "$D/no-such.ini" --offline "$D/one.log"
expect_status "no CAN in this kernel: a clear error" 1 "$LANDING" rig --profile handspring-emg --can vcan-none0
expect_grep "no CAN: the message says why" "$T_TMP/err" "cannot open vcan-none0"
expect_status "bench-rig: 2 s on the loopback" 0 "$LANDING" bench-rig --seconds 2 --events /dev/null
head -n 1 "$T_TMP/out" >"$D/bench.head"
expect_grep "bench-rig: the CSV header" "$D/bench.head" "^backend,samples,p50_us,p99_us,p999_us,max_us,lost$"
if awk -F, 'NR == 2 && $1 == "loopback" && $2 >= 300 && NF == 7 && $7 == 0 { ok = 1 } END { exit !ok }' "$T_TMP/out"; then
    pass "bench-rig: a row of 7 fields, PRED_GRF latencies measured, nothing lost"
else fail "bench-rig: row" "$(cat "$T_TMP/out")"; fi
expect_grep "bench-rig: CPU time per sample reported" "$T_TMP/err" "# cpu: loop thread .* us per landing sample"
finish
