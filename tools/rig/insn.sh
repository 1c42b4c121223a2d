#!/bin/sh
# tools/rig/insn.sh — instruction counts of the rig engine (make bench-rig-insn):
# callgrind's Ir inside rig_engine_sample over a SYNTHETIC 4-landing trial
# run offline, with and without the forecast, per landing sample (the
# 3600 samples between landings cost ~1.5 us each and are included; the
# numbers say how much). Prints numbers; not a test.
set -u
BUILD=${BUILD:-build}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
command -v valgrind >/dev/null || { echo "insn: valgrind missing (tools/deps.sh test)"; exit 1; }
"$BUILD/tools/rig-trial" --landings 4 --seed 7 "$W/four.log" >/dev/null
sed 's/^forecast_every = .*/forecast_every = 0 ; insn: no forecast/' data/rig/handspring-emg.ini >"$W/nofc.ini"
run() { # run NAME PROFILE EXTRA...
    name=$1
    prof=$2
    shift 2
    valgrind --tool=callgrind --callgrind-out-file="$W/$name.out" --toggle-collect=rig_engine_sample \
        "$BUILD/landing" rig --offline "$W/four.log" --profile "$prof" --events /dev/null "$@" >/dev/null 2>"$W/$name.vg"
    ir=$(grep -E '^(summary|totals):' "$W/$name.out" | head -n 1 | awk '{print $2}')
    echo "$ir"
}
ir_fc=$(run fc handspring-emg)
ir_nofc=$(run nofc "$W/nofc.ini")
awk -v a="$ir_fc" -v b="$ir_nofc" 'BEGIN {
    n = 400; s = 4000
    printf "rig engine, callgrind Ir inside rig_engine_sample, SYNTHETIC trial: %d samples, %d in landings (model 3, 2 steps per sample)\n", s, n
    printf "  with the forecast (done at once offline, same steps as live): %.0f Ir total, %.0f Ir per landing sample\n", a, a / n
    printf "  without the forecast:                                        %.0f Ir total, %.0f Ir per landing sample\n", b, b / n
    printf "  the forecast alone: %.0f Ir per landing sample\n", (a - b) / n
}'
