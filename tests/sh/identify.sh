#!/bin/sh
# tests/sh/identify.sh — `landing identify` (issue 12):
#   - a small identification of one trial runs and reports the bounds, the
#     identified values, the outcomes against the thesis and the load path;
#   - --readings selects the readings (bad ones are usage errors);
#   - --write into a copy of data/ rewrites exactly the three [touchdown]
#     lines of each trial (everything else byte-identical), the result
#     loads, and `simulate` then runs from the written state;
#   - simulate's CSV fills the thesis column where the thesis prints a value.
. tests/sh/lib.inc

expect_status "identify one trial, small budget" 0 "$LANDING" identify --trial front-somersault --evals 90 --threads 2
cp "$T_TMP/out" "$T_TMP/id.md"
expect_grep "identify: names the readings of the data" "$T_TMP/id.md" \
    "^## Identification \(mat=kelvin-voigt,flexion=printed,contact=columns,mp=stop\)"
expect_grep "identify: bounds row (sole 0-60 deg, H forward 0..80, MP rate 0)" "$T_TMP/id.md" \
    "^\| front somersault \| -?[0-9.]+ \.\.\. -?[0-9.]+ \| 0 \.\.\. 80 \| -?0 \.\.\. 0 \|"
expect_grep "identify: outcome row with the thesis's peak VGRF" "$T_TMP/id.md" "^\| peak VGRF \(N\) \| 7725 \|"
expect_grep "identify: extensor force row with Table 6.1's value" "$T_TMP/id.md" "^\| knee extensor force \(N\) \| 5442 \|"
expect_grep "identify: the load-path table" "$T_TMP/id.md" "^### The load path at the identified touchdown"
expect_status "identify --readings mat=hunt-crossley runs" 0 "$LANDING" identify --trial back-somersault --evals 90 \
    --readings mat=hunt-crossley,flexion=doubled --threads 2
expect_grep "identify --readings: named in the report" "$T_TMP/out" \
    "^## Identification \(mat=hunt-crossley,flexion=doubled,contact=columns,mp=stop\)"
expect_status "identify --readings mat=nonsense is a usage error" 2 "$LANDING" identify --readings mat=nonsense
expect_status "identify --trial nonsense is a usage error" 2 "$LANDING" identify --trial nonsense
expect_status "identify --write with --trial is a usage error" 2 "$LANDING" identify --write --trial handspring
expect_status "identify --write under other readings than the data's is a usage error" 2 "$LANDING" identify --write \
    --readings mat=hunt-crossley
expect_status "identify --write --relax is a usage error" 2 "$LANDING" identify --write --relax

# --write into a copy
mkdir -p "$T_TMP/copy"
cp -r data "$T_TMP/copy/"
expect_status "identify --write into a copy of data/" 0 "$LANDING" identify --evals 90 --threads 2 --write --data "$T_TMP/copy"
for t in front-somersault back-somersault handspring tsukahara; do
    a=data/trials/$t.ini
    b=$T_TMP/copy/data/trials/$t.ini
    if [ "$(wc -l <"$a")" -eq "$(wc -l <"$b")" ]; then pass "$t: line count kept"; else fail "$t: line count kept"; fi
    nd=$(diff "$a" "$b" | grep -c '^>')
    rest=$(diff "$a" "$b" | grep '^>' | grep -cvE '^> (com_ahead_of_mp_m|angular_momentum_kgm2ps|mp_dps) = -?[0-9.]+ ; identified \(landing identify --write')
    if [ "$nd" -le 3 ] && [ "$rest" -eq 0 ]; then pass "$t: only the three identified lines differ ($nd)"
    else fail "$t: only the three identified lines differ" "$(diff "$a" "$b" | head -c 600)"; fi
    expect_status "$t: simulate runs from the written data" 0 "$LANDING" simulate --trial "$t" --model 3 --data "$T_TMP/copy"
done

# simulate's thesis column (Tables 5.3-5.8, 6.1, 6.2, 4.21)
expect_status "simulate front somersault csv" 0 "$LANDING" simulate --trial front-somersault --model 3 --format csv
for row in "peak_vgrf_n,7725" "peak_hgrf_n,-900" "end_com_vy_mps,-0.6" "peak_ankle_jrf_n,13550" "peak_shank_torque_nm,363" \
    "peak_ankle_ext_force_n,6294" "peak_knee_ext_force_n,5442" "peak_hip_ext_force_n,3848" "time_peak_vgrf_s,0.053" \
    "score_pct,10.1" "max_shank_deformation_cm,1.38"; do
    expect_grep "simulate csv: $row" "$T_TMP/out" "^$row,-?[0-9.e+-]+$"
done
expect_status "simulate back somersault csv" 0 "$LANDING" simulate --trial back-somersault --model 3 --format csv
expect_grep "simulate csv: back somersault knee extensors (Table 6.2)" "$T_TMP/out" "^peak_knee_ext_force_n,3580,"
expect_grep "simulate csv: back somersault peak HGRF sign (+831)" "$T_TMP/out" "^peak_hgrf_n,831,"
finish
