#!/bin/sh
# tools/rig/scenarios.sh IFACE TMPDIR — the live rig on a real vcan interface,
# run in the qemu guest (tools/rig/vm.sh puts it in /test, the guest's /init
# runs it) or on a host whose kernel has CAN. Expects in the current
# directory: ./landing (static), ./rig-check, the SYNTHETIC trial logs made
# by tools/rig/rig-trial (e2e.log, link.log, burst.log, errors.log), the
# profiles in ./profiles/, and ./mode ("test" or "bench SECONDS").
# Each step prints "vcan-rig-NAME: N passed, N failed"; the e2e step also
# prints the prediction frames candump saw between RIG-PRED-BEGIN/END so the
# host can compare them with its own offline run.
iface=$1
tmp=$2
rc=0
mode=$(cat ./mode 2>/dev/null || echo test)
P=0
F=0
ok() { P=$((P + 1)); echo "ok   $1"; }
bad() { F=$((F + 1)); echo "FAIL $1"; rc=1; }
check() { # check NAME COMMAND...
    name=$1
    shift
    if "$@"; then ok "$name"; else bad "$name"; fi
}
summary() {
    echo "vcan-rig-$1: $P passed, $F failed"
    P=0
    F=0
}
receivers() { awk -v i="$iface" '$1 == i' /proc/net/can/rcvlist_all 2>/dev/null | wc -l; }
wait_receivers_above() { # wait until more than $1 receivers are registered (10 s at most)
    n=0
    while [ "$(receivers)" -le "$1" ] && [ $n -lt 200 ]; do
        sleep 0.05
        n=$((n + 1))
    done
}
count() { # count FILE REGEX: matching lines (0 if none or no file)
    c=$(grep -c "$2" "$1" 2>/dev/null)
    echo "${c:-0}"
}
wait_grep() { # wait_grep FILE REGEX COUNT SECONDS
    n=0
    while [ "$(count "$1" "$2")" -lt "$3" ] && [ $n -lt $(($4 * 10)) ]; do
        sleep 0.1
        n=$((n + 1))
    done
}
val() { grep "^$1=" "$2" | head -n 1 | cut -d= -f2; }
# start the rig in the background: start_rig NAME PROFILE [extra options]
# (--record: what it received and sent; --pred-out: what it computed)
start_rig() {
    name=$1
    prof=$2
    shift 2
    base=$(receivers)
    ./landing rig --can "$iface" --profile "$prof" --record "$tmp/$name-rec.log" --events "$tmp/$name-ev.log" \
        --pred-out "$tmp/$name-pred.log" "$@" >"$tmp/$name-out.txt" 2>&1 &
    RIG=$!
    wait_receivers_above "$base"
}
# candump as the observer of the rig's frames (0x200-0x2FF): a large buffer,
# its drops monitored (-d prints DROPCOUNT lines, moved to
# NAME-candump-drops.txt by stop_candump), kept across a link down (-D)
start_candump() {
    base=$(receivers)
    candump -L -d -D -r 4194304 "$iface,200:700" >"$tmp/$1-candump.raw" 2>/dev/null &
    DUMP=$!
    wait_receivers_above "$base"
}
stop_candump() { # stop_candump NAME
    stop "$DUMP" INT
    grep -v '^DROPCOUNT' "$tmp/$1-candump.raw" >"$tmp/$1-candump.log"
    grep '^DROPCOUNT' "$tmp/$1-candump.raw" >"$tmp/$1-candump-drops.txt"
}

# ---- accounting for what a loaded machine loses ------------------------------
# The frames of a candump -l log as ID#DATA lines: the inputs (all but the
# rig's own 0x2xx frames) or the predictions (PRED_GRF/FORECAST/INTERNAL).
inputs_of() { awk '$3 ~ /#/ && toupper($3) !~ /^2[0-9A-F][0-9A-F]#/ { print toupper($3) }' "$1"; }
preds_of() { awk 'toupper($3) ~ /^20[012]#/ { print toupper($3) }' "$1"; }
# left_out SUB FULL: how many lines of FULL the file SUB leaves out, when SUB
# is FULL with some lines left out and nothing else; "no" when it is not.
left_out() {
    awk 'FILENAME == ARGV[1] { full[++n] = $0; next }
         { while (1) { i++; if (i > n) { bad = 1; exit } if (full[i] == $0) break; miss++ } }
         END { if (bad) print "no"; else print miss + n - i }' "$2" "$1"
}
summary_count() { # summary_count EVLOG WORDS: the number before WORDS in the "summary: input" line
    sed -n "s/.*summary: input.* \([0-9][0-9]*\) $2.*/\1/p" "$1" | head -n 1
}
# accounted NAME PLAYED PROFILE: the live run judged against what it got,
# so that a loaded machine cannot fail it and a silent loss cannot pass it:
#   1. what the rig computed (--pred-out) is bit-equal to an offline run of
#      the frames it received (its --record), whatever was lost before;
#   2. it received the played frames with some left out and nothing else;
#      the left-out ones are its kernel drops (exactly, these are inputs
#      only) plus frames it counted as not recorded;
#   3. it sent (--record) what it computed with some left out, each a
#      counted refused send or frame not recorded (RIG_STATUS frames refused
#      count there too, so this is "at most");
#   4. candump saw what the rig sent (its 0x2xx frames) with exactly its own
#      counted drops (candump -d) left out.
# Sets LOSSLESS=1 when nothing at all was lost: then the caller also asks
# for bit-equality with an offline run of PLAYED itself.
accounted() {
    an=$1
    d=$tmp/$an
    # all but its own sends: the DROPCOUNT lines stay (the offline run then knows what the kernel dropped)
    awk 'toupper($3) !~ /^2[0-9A-F][0-9A-F]#/' "$d-rec.log" >"$d-rx.log"
    ./landing rig --offline "$d-rx.log" --profile "$3" --pred-out "$d-rx-offline.log" --events "$d-rx-offline-ev.log"
    if [ "$(preds_of "$d-pred.log" | wc -l)" = 0 ] && [ "$(preds_of "$d-rx-offline.log" | wc -l)" = 0 ]; then
        ok "$an: the rig computed no prediction live, nor does an offline run of the frames it received"
    elif ./rig-check compare "$d-pred.log" "$d-rx-offline.log"; then
        ok "$an: what the rig computed live is bit-equal to an offline run of the frames it received"
    else
        bad "$an: what the rig computed live differs from an offline run of the frames it received"
        grep -v "^#" "$d-ev.log" | grep "landing\|summary" | head -n 12 | sed 's/^/  live: /'
        grep -v "^#" "$d-rx-offline-ev.log" | grep "landing\|summary" | head -n 12 | sed 's/^/  offline: /'
    fi
    inputs_of "$2" >"$d-played.txt"
    inputs_of "$d-rx.log" >"$d-rx.txt"
    preds_of "$d-pred.log" >"$d-computed.txt"
    preds_of "$d-rec.log" >"$d-sent.txt"
    awk 'toupper($3) ~ /^2[0-9A-F][0-9A-F]#/ { print toupper($3) }' "$d-rec.log" >"$d-sent-all.txt"
    awk 'toupper($3) ~ /^2[0-9A-F][0-9A-F]#/ { print toupper($3) }' "$d-candump.log" >"$d-seen.txt"
    lost_in=$(left_out "$d-rx.txt" "$d-played.txt")
    lost_tx=$(left_out "$d-sent.txt" "$d-computed.txt")
    lost_seen=$(left_out "$d-seen.txt" "$d-sent-all.txt")
    kd=$(summary_count "$d-ev.log" "kernel drops")
    nr=$(summary_count "$d-ev.log" "not recorded")
    sr=$(summary_count "$d-ev.log" "sends refused")
    cdd=$(sed -n 's/^DROPCOUNT: dropped \([0-9]*\) .*/\1/p' "$d-candump-drops.txt" | awk '{ s += $1 } END { print s + 0 }')
    echo "  $an: input frames played $(wc -l <"$d-played.txt"), received $(wc -l <"$d-rx.txt") (left out: $lost_in);" \
        "predictions computed $(wc -l <"$d-computed.txt"), sent $(wc -l <"$d-sent.txt") (left out: $lost_tx);" \
        "rig frames sent $(wc -l <"$d-sent-all.txt"), candump saw $(wc -l <"$d-seen.txt") (left out: $lost_seen);" \
        "counted: ${kd:-?} kernel drops, ${nr:-?} not recorded, ${sr:-?} sends refused, $cdd candump drops"
    if [ -z "$kd" ] || [ -z "$nr" ] || [ -z "$sr" ]; then
        bad "$an: no 'summary: input' counts in the event log"
        LOSSLESS=0
        return
    fi
    check "$an: the rig received the played frames, the ones left out counted (kernel drops + not recorded)" \
        test "$lost_in" != no -a "$lost_tx" != no && test "$lost_in" -ge "$kd" -a "$((lost_in - kd + lost_tx))" -le "$((nr + sr))"
    check "$an: it sent what it computed, the predictions left out counted (refused / not recorded)" \
        test "$lost_tx" != no && test "$lost_tx" -le "$((sr + nr))"
    check "$an: candump saw the rig's frames with exactly its own counted drops left out" \
        test "$lost_seen" = "$cdd"
    LOSSLESS=0
    if [ "$lost_in" = 0 ] && [ "$lost_tx" = 0 ] && [ "$lost_seen" = 0 ]; then LOSSLESS=1; fi
}
stop() { # stop PID SIGNAL
    kill "-$2" "$1" 2>/dev/null
    wait "$1"
}

if [ "${mode%% *}" = bench ]; then
    secs=${mode#bench }
    echo "VCAN-PLAN 2"
    echo "VCAN-NOTE: $(nproc) CPU(s) in the guest"
    for prof in bench profiles/bench-no-forecast.ini; do
        echo "== bench-rig on vcan, profile $prof, $secs s"
        ./landing bench-rig --backend vcan --iface "$iface" --seconds "$secs" --profile "$prof" --format md \
            --events "$tmp/bench-ev.log"
        r=$?
        grep "summary: input" "$tmp/bench-ev.log"
        if [ $r -eq 0 ]; then ok "bench-rig ran ($prof)"; else bad "bench-rig exit $r ($prof)"; fi
        summary bench
    done
    exit $rc
fi
echo "VCAN-PLAN 5"

# ---- 1. end to end: canplayer -> vcan -> rig -> vcan -> candump, bit-equal to offline ----
echo "VCAN-STEP e2e"
start_candump e2e
start_rig e2e handspring-emg
t0=$(date +%s)
canplayer -I e2e.log "$iface=can0"
check "e2e: canplayer played the SYNTHETIC 2-landing trial" test $? -eq 0
wait_grep "$tmp/e2e-ev.log" "ended after" 2 60
echo "  canplayer + rig catching up: $(($(date +%s) - t0)) s"
sleep 0.3
stop "$RIG" TERM
check "e2e: the rig stopped cleanly on SIGTERM (exit 0)" test $? -eq 0
sleep 0.2
stop_candump e2e
./landing rig --offline e2e.log --profile handspring-emg --pred-out "$tmp/e2e-offline.log" --events "$tmp/e2e-off-ev.log"
check "e2e: the offline run of the same trial" test $? -eq 0
accounted e2e e2e.log handspring-emg
if [ "$LOSSLESS" = 1 ]; then
    ./rig-check compare "$tmp/e2e-candump.log" "$tmp/e2e-offline.log"
    check "e2e: nothing lost, and the prediction frames candump recorded are bit-equal to the offline run" test $? -eq 0
else
    echo "  e2e: frames were lost on this loaded machine (each counted above), so candump's frames are" \
        "judged against the offline run of what the rig received, not of the whole trial"
fi
./rig-check stats "$tmp/e2e-pred.log" >"$tmp/e2e-stats.txt"
./rig-check stats "$tmp/e2e-candump.log" >"$tmp/e2e-bus-stats.txt"
grep -v '^forecast' "$tmp/e2e-stats.txt"
gaps=$(val status_max_gaps "$tmp/e2e-bus-stats.txt")
if [ "$lost_in" = 0 ]; then
    check "e2e: two landings, 100 PRED_GRF each with consecutive seq (no sample skipped)" \
        test "$(val landings "$tmp/e2e-stats.txt")" = 2 -a "$(val landing_lengths "$tmp/e2e-stats.txt")" = "100,100"
else
    check "e2e: $lost_in input frames lost: the lost samples show as gaps (RIG_STATUS SampleGaps $gaps)" test "${gaps:-0}" -gt 0
fi
check "e2e: no frame held, no overflow" test "$(val held_frames "$tmp/e2e-stats.txt")" = 0 -a \
    "$(val overflow_frames "$tmp/e2e-stats.txt")" = 0
check "e2e: RIG_STATUS on the bus (10 Hz), states armed/landing/done seen" \
    test "$(val rig_status "$tmp/e2e-bus-stats.txt")" -ge 10 -a "$(val status_states "$tmp/e2e-bus-stats.txt")" = 0x0e
check "e2e: landing 2 started from its TD frames" grep -q "landing 2: .*state from TD frames" "$tmp/e2e-ev.log"
check "e2e: the event log has the summary (logs flushed on SIGTERM)" grep -q "stopped by a signal" "$tmp/e2e-ev.log"
grep "deadline\|summary: input\|summary: model" "$tmp/e2e-ev.log" | head -n 5 | sed 's/^/  /'
echo "RIG-PRED-BEGIN"
awk '$3 ~ /^20[012]#/' "$tmp/e2e-offline.log"
echo "RIG-PRED-END"
summary e2e

# ---- 2. interface down and back: counted, in RIG_STATUS and the log; predictions resume ----
echo "VCAN-STEP link"
start_candump link
start_rig link handspring-emg
sleep 0.5
ip link set "$iface" down
sleep 0.6
ip link set "$iface" up
sleep 0.5
canplayer -I link.log "$iface=can0"
wait_grep "$tmp/link-ev.log" "ended after" 1 60
sleep 0.3
stop "$RIG" TERM
check "link: the rig survived down/up and stopped cleanly" test $? -eq 0
sleep 0.2
stop_candump link
check "link: the event log has link down and link up" sh -c "grep -q 'link down' $tmp/link-ev.log && grep -q 'link up' $tmp/link-ev.log"
./rig-check stats "$tmp/link-rec.log" >"$tmp/link-stats.txt"
bits=$(val status_bits_or "$tmp/link-stats.txt")
check "link: a RIG_STATUS after the link came back has the link bit (0x10): $bits" test $((bits & 16)) -ne 0
check "link: the sends refused while down are counted (tx bit 0x20, FramesDropped > 0)" \
    test $((bits & 32)) -ne 0 -a "$(val status_max_dropped "$tmp/link-stats.txt")" -gt 0
./landing rig --offline link.log --profile handspring-emg --pred-out "$tmp/link-offline.log" --events /dev/null
accounted link link.log handspring-emg
if [ "$LOSSLESS" = 1 ]; then
    ./rig-check compare "$tmp/link-candump.log" "$tmp/link-offline.log"
    check "link: nothing lost after the outage: the landing is predicted in full, bit-equal to offline" test $? -eq 0
else
    echo "  link: frames were lost on this loaded machine (each counted above)"
fi
summary link

# ---- 3. kernel drops: a small receive buffer and canplayer at full speed ----
echo "VCAN-STEP drops"
start_candump drops
start_rig drops profiles/small-rcvbuf.ini
canplayer -t -g 0 -I e2e.log "$iface=can0"
sleep 2
stop "$RIG" TERM
check "drops: the rig survived a burst it could not keep up with" test $? -eq 0
sleep 0.2
stop_candump drops
accounted drops e2e.log profiles/small-rcvbuf.ini
check "drops: frames were lost here (the accounting above was tested on a loss): $lost_in" test "$lost_in" != no -a "$lost_in" != 0
./rig-check stats "$tmp/drops-rec.log" >"$tmp/drops-stats.txt"
bits=$(val status_bits_or "$tmp/drops-stats.txt")
check "drops: kernel drops in the event log" grep -q "kernel dropped frames" "$tmp/drops-ev.log"
check "drops: RIG_STATUS drops bit (0x08) and FramesDropped > 0: bits $bits" \
    test $((bits & 8)) -ne 0 -a "$(val status_max_dropped "$tmp/drops-stats.txt")" -gt 0
check "drops: the lost samples show as gaps (RIG_STATUS SampleGaps > 0)" test "$(val status_max_gaps "$tmp/drops-stats.txt")" -gt 0
grep "summary: input" "$tmp/drops-ev.log" | sed 's/^/  /'
summary drops

# ---- 4. bus errors and a burst from the bus ----
echo "VCAN-STEP errors"
start_rig errors handspring-emg
canplayer -I burst.log "$iface=can0"
cansend "$iface" 20000004#0004000000000000
cansend "$iface" 20000004#0010000000000000
wait_grep "$tmp/errors-ev.log" "ended after" 1 60
sleep 0.3
stop "$RIG" TERM
check "errors: the rig stopped cleanly" test $? -eq 0
./rig-check stats "$tmp/errors-rec.log" >"$tmp/errors-stats.txt"
bits=$(val status_bits_or "$tmp/errors-stats.txt")
check "errors: error frames counted in the event log" grep -q "error frame: .*error class" "$tmp/errors-ev.log"
check "errors: RIG_STATUS bus-error bit (0x04): bits $bits" test $((bits & 4)) -ne 0
check "errors: the burst of samples canplayer released at once is counted (log, timing bit 0x80)" \
    sh -c "grep -q 'burst:' $tmp/errors-ev.log && test \$(( $bits & 128 )) -ne 0"
summary errors

# ---- 5. SIGINT in the middle of a landing: logs complete ----
echo "VCAN-STEP signal"
start_rig signal handspring-emg
canplayer -I link.log "$iface=can0" &
PLAY=$!
wait_grep "$tmp/signal-ev.log" "landing 1: touchdown" 1 30
sleep 0.05
stop "$RIG" INT
r=$?
wait "$PLAY"
check "signal: SIGINT during a landing: exit 0" test $r -eq 0
check "signal: the event log ends with the summary" sh -c "tail -n 3 $tmp/signal-ev.log | grep -q 'stopped by a signal'"
./rig-check stats "$tmp/signal-rec.log" >"$tmp/signal-stats.txt"
check "signal: the recorder's log is complete and readable (no torn last line)" test "$(val bad_lines "$tmp/signal-stats.txt")" = 0
check "signal: the recorder has the frames sent before the stop" test "$(val pred_grf "$tmp/signal-stats.txt")" -gt 0
if [ $F -gt 0 ]; then
    tail -n 8 "$tmp/signal-ev.log" | sed 's/^/  ev: /'
    grep -v '^forecast' "$tmp/signal-stats.txt" | head -n 8 | sed 's/^/  rec: /'
    tail -n 3 "$tmp/signal-rec.log" | sed 's/^/  rec: /'
fi
summary signal
exit $rc
