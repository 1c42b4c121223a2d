#!/bin/sh
# tests/sh/opensim.sh — the OpenSim files (issue 16, docs/OPENSIM.md), checked by an
# independent reader of OpenSim's storage format (tests/sh/opensim/storage_check.py:
# header keys, column count, row count, numbers, monotonic time):
#   - simulate --opensim: kinematics .mot (joint angles in degrees, inDegrees=yes) and the
#     external-loads .mot (ground_force_v*, _p*, ground_torque_*), their CSVs the same values;
#     the exported peak vertical force is the summary's; imported back, the loads are the
#     rig bus's forces (y up -> z, x forward -> y);
#   - diagnose --opensim: the measured, base and extended files of a trial;
#   - the writer refuses a time that does not increase (tests/test_io.c covers the writer).
. tests/sh/lib.inc
D=$T_TMP
PY=/usr/bin/python3
CHK=tests/sh/opensim/storage_check.py
KIN=time,com_tx,com_ty,trunk_tilt,shoulder_angle,hip_angle,knee_angle,ankle_angle,mp_angle
GRF=time,ground_force_vx,ground_force_vy,ground_force_vz,ground_force_px,ground_force_py,ground_force_pz,ground_torque_x,ground_torque_y,ground_torque_z

check() { # NAME FILE ARGS...: the storage reader accepts it
    name=$1; f=$2; shift 2
    if out=$($PY $CHK "$f" "$@" 2>&1); then pass "$name: $out"; echo "$out" >"$f.chk"; else fail "$name" "$out"; fi
}

expect_status "simulate --opensim" 0 "$LANDING" simulate --trial handspring --model 3 --format csv --opensim "$D/hs"
peak=$(sed -n 's/^peak_vgrf_n,[^,]*,//p' "$T_TMP/out")
check "kinematics .mot parses as OpenSim storage" "$D/hs_kinematics.mot" --in-degrees yes --labels "$KIN" --csv "$D/hs_kinematics.csv"
check "external loads .mot parses as OpenSim storage" "$D/hs_grf.mot" --in-degrees no --labels "$GRF" --csv "$D/hs_grf.csv"
vy=$(cut -d' ' -f5 "$D/hs_grf.mot.chk")
if awk -v a="$vy" -v b="$peak" 'BEGIN { exit !(b > 1000 && (a - b) / b < 1e-4 && (b - a) / b < 1e-4) }'
then pass "the exported peak ground_force_vy $vy N is the summary's peak VGRF $peak N"
else fail "exported peak" "mot $vy, summary $peak"; fi
rows=$(cut -d' ' -f2 "$D/hs_grf.mot.chk")
if [ "$rows" -ge 200 ]; then pass "one row a model step ($rows rows for 0.1 s)"; else fail "rows" "$rows"; fi
hip=$(awk -F'\t' 'f && $1 == "0.000000" { print $6 } /^time/ { f = 1 }' "$D/hs_kinematics.mot")
tdhip=$(sed -n 's/^hip_deg *= *\([0-9.]*\).*/\1/p' data/trials/handspring.ini)
if [ -n "$hip" ] && awk -v a="$hip" -v b="$tdhip" 'BEGIN { exit !(a - b < 0.01 && b - a < 0.01) }'
then pass "hip_angle at t = 0 is the trial's touchdown hip angle ($hip deg, data/trials/handspring.ini)"
else fail "hip_angle at t = 0" "mot '$hip', data '$tdhip'"; fi
expect_status "the external loads imported back" 0 "$LANDING" import "$D/hs_grf.mot" --csv "$D/back.csv" --sign keep
res=$(awk -F'\t' 'BEGIN { n = 0 } NR == FNR { if (f) { vx[n] = $2; vy[n] = $3; n++ }; if ($1 == "time") f = 1; next }
          FNR > 1 { split($0, c, ","); k = FNR - 2; d1 = c[3] - vx[k]; d2 = c[4] - vy[k]; if (d1 < 0) d1 = -d1
              if (d2 < 0) d2 = -d2; if (d1 > m) m = d1; if (d2 > m) m = d2; cnt++ }
          END { printf "%d %g", cnt, m }' "$D/hs_grf.mot" "$D/back.csv")
set -- $res
if [ "$1" -eq "$rows" ] && awk -v m="$2" 'BEGIN { exit !(m < 1e-6) }'
then pass "imported back: bus Fz = ground_force_vy and Fy = ground_force_vx in all $1 rows"
else fail "round trip" "$1 rows, largest difference $2"; fi

# diagnose on a stored (SYNTHETIC) trial: measured, base and extended
expect_status "diagnose --opensim" 0 "$LANDING" diagnose --trial data/trials/recorded/tsukahara.log --threads 2 --opensim "$D/dg"
for w in measured_grf base_grf base_kinematics extended_grf extended_kinematics; do
    f="$D/dg/tsukahara.log_$w.mot"
    case $w in *kinematics) args="--in-degrees yes --labels $KIN" ;; *) args="--in-degrees no --labels $GRF" ;; esac
    # shellcheck disable=SC2086
    check "diagnose: $w.mot parses" "$f" $args --csv "${f%.mot}.csv"
done
m=$(cut -d' ' -f5 "$D/dg/tsukahara.log_measured_grf.mot.chk"); b=$(cut -d' ' -f5 "$D/dg/tsukahara.log_base_grf.mot.chk")
if awk -v a="$m" -v b="$b" 'BEGIN { exit !(a > 1000 && b > 1000 && (a - b) / a < 0.05 && (b - a) / a < 0.05) }'
then pass "diagnose: the measured and the base model's peak vertical force agree within 5 % ($m N, $b N: no effect hidden)"
else fail "diagnose peaks" "measured $m, base $b"; fi
finish
