#!/bin/sh
# tests/sh/live_path.sh — the rig's prediction against the stored recorded
# trials made from the same model with nothing hidden (issue 15, the live
# path): on every effect-free trial of data/trials/recorded (SYNTHETIC, made
# by landing synth; "effects = none" in its sidecar), with the trial's own
# activations (ramps), PRED_GRF against the recorded Fz: RMS <= 2 % of the
# peak, the peak within 1 % and 1 ms; the contact fitted within 0.1 ms of
# the one the sidecar gives; no negative PredFz, with ramps and with EMG.
# Measured and recorded Fz both come from the PRED_GRF frames (predicted,
# and measured - predicted) via rig-check accuracy.
. tests/sh/lib.inc
CHECKER=$BUILD/tools/rig-check
D=$T_TMP
val() { grep "^$1=" "$2" | head -n 1 | cut -d= -f2; }
side() { grep "^$1 = " "$2" | head -n 1 | sed 's/^[^=]*= *//; s/ *;.*//'; }
n=0
for ini in data/trials/recorded/*.log.ini; do
    [ "$(side effects "$ini")" = none ] || continue
    log=${ini%.ini}
    b=$(basename "$log" .log)
    trial=$(side data_trial "$ini")
    n=$((n + 1))
    for mode in ramps emg; do
        sed "s/^trial = .*/trial = $trial ; test: the recording's trial/" "data/rig/handspring-$mode.ini" >"$D/$b-$mode.ini"
        expect_status "$b ($mode): rig --offline" 0 "$LANDING" rig --offline "$log" --profile "$D/$b-$mode.ini" \
            --pred-out "$D/$b-$mode.pred" --events "$D/$b-$mode.ev"
        "$CHECKER" accuracy "$D/$b-$mode.pred" >"$D/$b-$mode.acc"
        echo "  $b $mode: $(tr '\n' ' ' <"$D/$b-$mode.acc")"
        # an empty value (rig-check wrote nothing) must not read as 0
        if awk -v m="$(val min_pred_n "$D/$b-$mode.acc")" 'BEGIN { exit !(m != "" && m >= 0) }'; then
            pass "$b ($mode): no negative PredFz (min $(val min_pred_n "$D/$b-$mode.acc") N)"
        else fail "$b ($mode): PredFz down to $(val min_pred_n "$D/$b-$mode.acc") N"; fi
    done
    A=$D/$b-ramps.acc
    if awk -v r="$(val rms_pct "$A")" -v e="$(val peak_err_pct "$A")" -v t="$(val peak_dt_ms "$A")" \
        'BEGIN { if (r == "" || e == "" || t == "") exit 1; if (e < 0) e = -e; if (t < 0) t = -t; exit !(r <= 2.0 && e <= 1.0 && t <= 1) }'; then
        pass "$b: PRED_GRF vs recorded Fz: RMS $(val rms_pct "$A") % of peak, peak $(val peak_err_pct "$A") %, $(val peak_dt_ms "$A") ms"
    else fail "$b: RMS $(val rms_pct "$A") %, peak $(val peak_err_pct "$A") %, $(val peak_dt_ms "$A") ms"; fi
    # the contact: the sidecar's touchdown_t_us against the trigger sample's time less the fitted lag
    td_us=$(side touchdown_t_us "$ini")
    t0_us=$(side first_sample_t_us "$ini")
    trig=$(sed -n 's/.*landing 1: touchdown at sample \([0-9]*\) .*/\1/p' "$D/$b-ramps.ev")
    lag=$(sed -n 's/.*contact fitted \([0-9.]*\) ms before the trigger.*/\1/p' "$D/$b-ramps.ev")
    if [ -n "$trig" ] && [ -n "$lag" ] && awk -v tr="$trig" -v lag="$lag" -v td="$td_us" -v t0="$t0_us" \
        'BEGIN { truth = (t0 + tr * 1000 - td) / 1000; d = lag - truth; if (d < 0) d = -d; printf "  contact: fitted %.2f ms, truth %.3f ms\n", lag, truth; exit !(d <= 0.1) }'; then
        pass "$b: the contact fitted within 0.1 ms of the sidecar's"
    else fail "$b: contact fitted '$lag' ms before trigger sample '$trig'"; fi
done
if [ $n -ge 4 ]; then pass "$n effect-free stored trials checked"; else fail "only $n effect-free stored trials"; fi
finish
