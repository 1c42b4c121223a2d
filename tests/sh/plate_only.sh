#!/bin/sh
# tests/sh/plate_only.sh — recordings as labs have them (issue 13, item 4):
#   - a plate-only log (frames 0x100/0x101, no EMG) is a complete recording;
#   - a log with only 200 quiet samples before the impact: the zero window
#     adapts (and says how many samples it used), the impact stays out of
#     the offset, touchdown and peak come out right;
#   - diagnose on such logs: says how many samples the zero used, finds
#     nothing in effect-free ones, names and sizes an effect hidden in them;
#   - too little quiet data: replay, rig --offline and diagnose stop with an
#     error naming the window.
# Made from SYNTHETIC landing and drop logs (landing synth), cut to 200 ms
# before the kinematic touchdown and stripped of their EMG frames. "Right"
# is checked two ways: against the uncut log with EMG (same data, long
# window) and against an awk computation straight from the log's hex.
. tests/sh/lib.inc
D=$T_TMP

# cut LOG MS OUT: keep frames from MS ms before the sidecar's touchdown on, without 0x110/0x111
cut_log() {
    td=$(sed -n 's/^touchdown_t_us = \([0-9]*\).*/\1/p' "$1.ini")
    awk -v td="$td" -v ms="$2" '{
        t = substr($1, 2, length($1) - 2); split(t, a, "."); us = a[1] * 1000000 + a[2]
        id = $3; sub(/#.*/, "", id)
        if (us >= td - ms * 1000 && id != "110" && id != "111") print }' "$1" >"$3"
    cp "$1.ini" "$3.ini"
}

# awk_ref LOG: "TD_SEQ PEAK_N" from the hex: Fz = int16 bytes 4-5 x 0.5 N; offset = mean of
# the first 100 samples (quiet by construction); touchdown = first Fz >= offset + 25 N
awk_ref() {
    awk 'BEGIN { n = 0 } $3 ~ /^100#/ {
        h = substr($3, 5); b4 = substr(h, 9, 2); b5 = substr(h, 11, 2); sq = substr(h, 13, 2)
        v = ("0x" b5 b4) + 0; if (v >= 32768) v -= 65536
        fz[n] = v * 0.5; seq[n] = ("0x" sq) + 0; n++ }
        END { for (i = 0; i < 100; i++) s += fz[i]; off = s / 100; td = -1; pk = -1e9
              for (i = 0; i < n; i++) { z = fz[i] - off; if (td < 0 && z >= 25) td = seq[i]; if (z > pk) pk = z }
              printf "%d %.2f\n", td, pk }' "$1"
}

summary_td() { sed -n 's/^touchdown: sample [0-9]* (seq \([0-9]*\)).*/\1/p' "$1"; }
summary_peak() { sed -n 's/^peak Fz: *\([-0-9.]*\) N.*/\1/p' "$1"; }

"$LANDING" synth --out "$D/drop.log" --drop model.1 --v-down 5.25 --seed 3 >/dev/null 2>&1
"$LANDING" synth --out "$D/land.log" --trial handspring --seed 5 >/dev/null 2>&1
cut_log "$D/drop.log" 200 "$D/drop200.log"
cut_log "$D/land.log" 200 "$D/land200.log"
if grep -q ' 11[01]#' "$D/drop200.log" "$D/land200.log"; then fail "the cut logs carry no EMG frame"; else pass "the cut logs carry no EMG frame"; fi

for k in drop land; do
    L=$D/${k}200.log
    expect_status "$k, plate only, 200 ms before impact: replay" 0 "$LANDING" replay "$L"
    cp "$T_TMP/out" "$D/$k.cut.out"
    expect_grep "$k: every sample complete (no EMG expected)" "$D/$k.cut.out" '^samples: +([0-9]+) \(\1 complete, 0 incomplete\)'
    expect_grep "$k: EMG reported absent" "$D/$k.cut.out" '^EMG: +none in this recording \(plate only'
    expect_grep "$k: the zero window adapted and says so (fewer than 200, at least 20)" "$D/$k.cut.out" \
        '^plate: +offset .*\(mean of (2[0-9]|[3-9][0-9]|1[0-9][0-9]) samples ending 100 samples before the trigger'
    expect_grep "$k: no condition" "$D/$k.cut.out" '^conditions: 0$'
    "$LANDING" replay "$D/$k.log" >"$D/$k.full.out" 2>&1
    td_cut=$(summary_td "$D/$k.cut.out"); td_full=$(summary_td "$D/$k.full.out")
    pk_cut=$(summary_peak "$D/$k.cut.out"); pk_full=$(summary_peak "$D/$k.full.out")
    if [ -n "$td_cut" ] && [ "$td_cut" = "$td_full" ]; then pass "$k: touchdown at the uncut log's sample (seq $td_cut)"
    else fail "$k: touchdown" "cut: '$td_cut', uncut: '$td_full'"; fi
    # the offsets differ by the mean of the noise over 200 vs ~100 samples: well under 1 N
    if [ -n "$pk_cut" ] && awk -v a="$pk_cut" -v b="$pk_full" 'BEGIN { exit !(a - b < 1 && b - a < 1 && b > 1000) }'
    then pass "$k: peak Fz $pk_cut N, the uncut log's $pk_full N within 1 N"
    else fail "$k: peak Fz" "cut '$pk_cut', uncut '$pk_full'"; fi
    set -- $(awk_ref "$L")
    if [ "$1" = "$td_cut" ] && awk -v a="$pk_cut" -v b="$2" 'BEGIN { exit !(a - b < 0.6 && b - a < 0.6) }'
    then pass "$k: touchdown and peak as the awk computation from the hex (seq $1, $2 N)"
    else fail "$k: against awk" "awk: seq $1 peak $2; replay: seq $td_cut peak $pk_cut"; fi
    expect_status "$k: diagnose runs on the plate-only log" 0 "$LANDING" diagnose --trial "$L" --threads 2
    cp "$T_TMP/out" "$D/$k.diag.md"
    # the same count replay printed: the offset's samples, fewer than the 200 of the window
    n0=$(sed -n 's/^plate: .*(mean of \([0-9]*\) samples ending.*/\1/p' "$D/$k.cut.out")
    expect_grep "$k: diagnose says how many samples the plate zero used (replay's $n0 of 200)" "$D/$k.diag.md" \
        "^Plate zero: .*${k}200.log ${n0:-none} of 200 samples ending 100 before it"
    expect_grep "$k: diagnose finds nothing missing on the effect-free plate-only log" "$D/$k.diag.md" \
        '^Nothing is missing beyond noise'
done
expect_grep "landing: diagnose says the EMG comparison is skipped" "$D/land.diag.md" \
    '^EMG: no recording carries EMG frames \(plate only\): the EMG comparison is skipped'
expect_status "landing: rig --offline (ramps profile) on the plate-only log" 0 \
    "$LANDING" rig --offline "$D/land200.log" --profile handspring-ramps --pred-out "$D/pred.log" --events "$D/ev.log"
expect_grep "landing: rig: one landing" "$D/ev.log" 'summary: [0-9]+ samples, 1 landings'
expect_grep "landing: rig: nothing held or incomplete" "$D/ev.log" 'summary: input: 0 samples missing, 0 incomplete, 0 held'
n_grf=$(grep -c ' 200#' "$D/pred.log")
if [ "$n_grf" -ge 90 ]; then pass "landing: rig: $n_grf PRED_GRF frames"; else fail "landing: rig: PRED_GRF" "$n_grf"; fi
expect_status "landing: rig --offline, EMG-driven profile: runs" 0 \
    "$LANDING" rig --offline "$D/land200.log" --profile handspring-emg --events "$D/ev2.log"
expect_grep "landing: rig, EMG profile: says the recording has no EMG for it" "$D/ev2.log" \
    'no EMG in this sample \(a plate-only recording\?\)'

# a hidden effect in plate-only logs with 200 samples before impact: named and sized as in a full
# recording (the landing's EMG evidence is absent, the plate's forces carry the effect)
for v in 4.30 5.25 6.50; do
    "$LANDING" synth --out "$D/dm$v.log" --drop model.1 --v-down $v --seed 11 --effect mat_mass=3 >/dev/null 2>&1
    cut_log "$D/dm$v.log" 200 "$D/dm${v}c.log"
done
expect_status "drops with 3 kg of mat mass hidden, plate only, 200 ms: diagnose" 0 "$LANDING" diagnose \
    --trial "$D/dm4.30c.log" --trial "$D/dm5.25c.log" --trial "$D/dm6.50c.log" --threads 2
m=$(sed -n 's/^| \*\*mat_mass\*\* | added_mass_kg = \([0-9.]*\) .*ADDED.*/\1/p' "$T_TMP/out")
if [ -n "$m" ] && awk -v m="$m" 'BEGIN { exit !(m > 2.7 && m < 3.3) }'; then pass "  ... mat_mass named, $m kg (hidden 3)"
else fail "  ... mat_mass named and sized within 10 %" "got '$m'"; fi
# two landings: since issue 12's model one plate-only handspring cannot tell the ankle's
# strength from an electromechanical delay within its touchdown's stated uncertainty (the
# diagnosis says "undecided", emd 1.1 sd behind); a second skill tells them apart
"$LANDING" synth --out "$D/ls.log" --trial handspring --seed 5 --effect strength:ankle=0.55 >/dev/null 2>&1
"$LANDING" synth --out "$D/lf.log" --trial front-somersault --seed 5 --effect strength:ankle=0.55 >/dev/null 2>&1
cut_log "$D/ls.log" 200 "$D/lsc.log"
cut_log "$D/lf.log" 200 "$D/lfc.log"
expect_status "two landings with ankle strength x0.55 hidden, plate only, 200 ms: diagnose" 0 \
    "$LANDING" diagnose --trial "$D/lsc.log" --trial "$D/lfc.log" --threads 2
f=$(sed -n 's/^- \*\*strength error at one joint\*\*: ankle plantar-flexor strength x\([0-9.]*\) .*/\1/p' "$T_TMP/out")
if [ -n "$f" ] && awk -v f="$f" 'BEGIN { exit !(f > 0.5 && f < 0.6) }'; then pass "  ... strength:ankle named, x$f (hidden 0.55)"
else fail "  ... strength:ankle named and sized within 10 %" "got '$f'"; fi

# too little quiet data: 50 samples before the impact (the window needs 20 + the 100 pretrigger)
cut_log "$D/drop.log" 50 "$D/drop50.log"
expect_status "50 ms before impact: replay stops" 1 "$LANDING" replay "$D/drop50.log"
expect_grep "replay: the error names the window" "$T_TMP/err" \
    'the plate could not be zeroed before its trigger at sample [0-9]+ \([0-9]+ sample\(s\) before it; the zero window needs 20 ending --pretrigger 100'
expect_grep "replay: no touchdown and no peak printed from an unzeroed plate" "$T_TMP/out" '^touchdown: none: the plate could not be zeroed'
if grep -q '^peak' "$T_TMP/out"; then fail "replay: a peak was printed from an unzeroed plate"; else pass "replay: no peak printed"; fi
expect_status "50 ms before impact, --pretrigger 20: replay zeroes and finds the touchdown" 0 \
    "$LANDING" replay "$D/drop50.log" --pretrigger 20
expect_grep "--pretrigger 20: touchdown" "$T_TMP/out" '^touchdown: sample'
expect_status "50 ms before impact: diagnose stops" 1 "$LANDING" diagnose --trial "$D/drop50.log"
expect_grep "diagnose: the error names the window" "$T_TMP/err" 'the plate could not be zeroed: its trigger at sample [0-9]+ came after only [0-9]+ sample\(s\); the zero window needs 20 ending 100'
expect_status "50 ms before impact: rig --offline stops" 1 "$LANDING" rig --offline "$D/drop50.log" --profile handspring-ramps --events "$D/ev3.log"
expect_grep "rig: the error says so" "$T_TMP/err" 'the plate could not be zeroed before 1 trigger'
expect_grep "rig: the event log names the sample and the window" "$D/ev3.log" 'plate not zeroed .*sample [0-9]+.*needs 20 sample\(s\) ending 100'
finish
