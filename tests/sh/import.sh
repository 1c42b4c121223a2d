#!/bin/sh
# tests/sh/import.sh — `landing import` on real files (issue 16):
#   - the measured drop jump (tests/data/real, MIT): imported and replayed, its touchdown,
#     peak vertical force in body weights and the peak's time against an awk computation
#     of the same file (peak within 0.5 %, time within 1 ms); the two-plate file, the
#     one-column file, plate 1 alone; the countermovement and squat jumps cropped to their
#     flight phase (they start with the person standing on the plate);
#   - the c3d.org sample suite (tests/data/c3d): all six Intel/DEC/SGI integer/real
#     variants of one trial give the same analog values and markers, and each the values an
#     independent reader (tests/sh/import/c3d_read.py) finds in it; the TYPE-2 and TYPE-4 plate
#     computations give the outputs the sample's own spreadsheet (TYPE-4.XLS, read with
#     python3-xlrd) states, through a C3D written by an independent writer; the sample
#     plates' vertical force against a computation in awk of their channels, and those
#     channels against the independent reader;
#   - truncated and corrupted C3D files: a clear error with the byte offset, exit 1, no crash;
#   - text input: CRLF, comma, tab, OpenSim .mot with two plates (summed or chosen),
#     a bad number reported at file:line:column, an OpenSim header whose row or column count
#     is not the file's refused at its line;
#   - diagnose on an imported trial (a stored trial's plate through an OpenSim .mot) with its
#     sidecar completed: the stored trial's gaps and verdict.
. tests/sh/lib.inc
D=$T_TMP
PY=/usr/bin/python3
R=tests/data/real/vertical-jumps-fz
C=tests/data/c3d

# --- the measured drop jump --------------------------------------------------------------
expect_status "drop jump: import (2 plates summed, --rate 1000)" 0 "$LANDING" import "$R/Dual-DJ-Fz.txt" --rate 1000 --out "$D/dj.log"
expect_grep "drop jump: the sidecar states the rate and that it was given" "$D/dj.log.ini" '^file_rate_hz = 1000 '
expect_grep "drop jump: the sidecar says which plates" "$D/dj.log.ini" "^plates = 2 plate\(s\), summed: 'FP1' 'FP2'"
expect_grep "drop jump: the sidecar says what diagnose still needs" "$D/dj.log.ini" '^#   \[recording\] kind = landing \| drop'
expect_grep "drop jump: the sidecar states the body weight and how" "$D/dj.log.ini" '^body_weight_n = [0-9.]+ ; landing import \(mean Fz of the quietest'
expect_status "drop jump: replay" 0 "$LANDING" replay "$D/dj.log"
cp "$T_TMP/out" "$D/dj.replay"
# awk, from the file alone: Fz = FP1 + FP2; baseline = mean of the first 1000 samples (the
# jumper is on the box); touchdown = first sample 25 N above it; body weight = mean of the last
# 500 samples (standing after the jump); peak = the largest Fz - baseline and its sample
set -- $(awk -F'\t' 'NR > 1 { sub(/\r$/, "", $2); fz[n++] = $1 + $2 }
    END { for (i = 0; i < 1000; i++) b += fz[i]; b /= 1000
          for (i = n - 500; i < n; i++) w += fz[i]; w /= 500
          td = -1; pk = -1e9
          for (i = 0; i < n; i++) { z = fz[i] - b; if (td < 0 && z >= 25) td = i; if (td >= 0 && z > pk) { pk = z; ip = i } }
          printf "%d %.4f %d %.4f\n", td, pk, ip, pk / w }' "$R/Dual-DJ-Fz.txt")
a_td=$1; a_pk=$2; a_ip=$3; a_bw=$4
r_td=$(sed -n 's/^touchdown: sample \([0-9]*\) .*/\1/p' "$D/dj.replay")
r_pk=$(sed -n 's/^peak Fz: *\([0-9.]*\) N = .*/\1/p' "$D/dj.replay")
r_bw=$(sed -n 's/^peak Fz: .* = \([0-9.]*\) BW .*/\1/p' "$D/dj.replay")
r_t=$(sed -n 's/^peak Fz: .* at +\([0-9.]*\) ms from touchdown/\1/p' "$D/dj.replay")
if [ -n "$r_td" ] && [ "$r_td" = "$a_td" ]; then pass "drop jump: touchdown at sample $r_td, as awk finds it"
else fail "drop jump: touchdown" "replay '$r_td', awk '$a_td'"; fi
if awk -v a="$r_bw" -v b="$a_bw" 'BEGIN { d = (a - b) / b; exit !(a > 0 && d < 0.005 && d > -0.005) }'
then pass "drop jump: peak $r_bw BW (replay) vs $a_bw BW (awk): within 0.5 %"
else fail "drop jump: peak in body weights" "replay '$r_bw', awk '$a_bw'"; fi
if awk -v a="$r_pk" -v b="$a_pk" 'BEGIN { d = (a - b) / b; exit !(a > 0 && d < 0.005 && d > -0.005) }'
then pass "drop jump: peak $r_pk N vs $a_pk N: within 0.5 %"
else fail "drop jump: peak in N" "replay '$r_pk', awk '$a_pk'"; fi
if awk -v t="$r_t" -v ip="$a_ip" -v td="$a_td" 'BEGIN { d = t - (ip - td); exit !(t != "" && d <= 1 && d >= -1) }'
then pass "drop jump: peak at +$r_t ms after touchdown, awk +$((a_ip - a_td)) ms: within 1 ms"
else fail "drop jump: peak time" "replay '+$r_t' ms, awk sample $a_ip - $a_td"; fi
expect_status "drop jump: rig --offline takes the imported log" 0 "$LANDING" rig --offline "$D/dj.log" --profile handspring-ramps --events "$D/dj.ev"
expect_grep "drop jump: rig: the landing ran from the plate's touchdown" "$D/dj.ev" 'landing 1: touchdown at sample 1894'
expect_status "drop jump: diagnose reads it and says what the sidecar lacks" 1 "$LANDING" diagnose --trial "$D/dj.log"
expect_grep "drop jump: diagnose names the missing sidecar key" "$T_TMP/err" 'kind'
expect_status "drop jump, one-column file (no header, FP1 + FP2)" 0 "$LANDING" import "$R/Single-DJ-Fz.txt" --rate 1000 --out "$D/dj1.log"
"$LANDING" replay "$D/dj1.log" >"$D/dj1.replay" 2>&1
if [ "$(sed -n 's/^touchdown: sample \([0-9]*\) .*/\1/p' "$D/dj1.replay")" = "$a_td" ] &&
   awk -v a="$(sed -n 's/^peak Fz: *\([0-9.]*\) N.*/\1/p' "$D/dj1.replay")" -v b="$r_pk" 'BEGIN { exit !(a - b < 1 && b - a < 1) }'
then pass "drop jump: the one-column file gives the same touchdown and peak (within 1 N: its values are rounded)"
else fail "drop jump: one-column file" "$(grep -E '^(touchdown|peak Fz)' "$D/dj1.replay")"; fi
expect_status "drop jump: --plate 1 alone" 0 "$LANDING" import "$R/Dual-DJ-Fz.txt" --rate 1000 --plate 1 --csv "$D/p1.csv"
a_p1=$(awk -F'\t' 'NR > 1 && $1 > m { m = $1 } END { printf "%.3f", m }' "$R/Dual-DJ-Fz.txt")
i_p1=$(awk -F, 'NR > 1 && $4 > m { m = $4 } END { printf "%.3f", m }' "$D/p1.csv")
if [ "$a_p1" = "$i_p1" ]; then pass "drop jump: plate 1's peak $i_p1 N, as in the file"; else fail "--plate 1" "file $a_p1, import $i_p1"; fi
expect_status "a file without a time column and no --rate: refused" 1 "$LANDING" import "$R/Dual-DJ-Fz.txt" --out "$D/x.log"
expect_grep "no rate: says to give --rate" "$T_TMP/err" 'give the sample rate with --rate HZ'

# countermovement and squat jumps: standing at the start, so cropped to the flight (awk finds it)
for j in CMJ SJ; do
    set -- $(awk -F'\t' 'NR > 1 { sub(/\r$/, "", $2); fz[n++] = $1 + $2 }
        END { for (i = 0; i < n && fz[i] > 25; i++); off = i
              for (; i < n && fz[i] < 25; i++); td = i
              m = -1; for (k = td; k < n && k < td + 1000; k++) if (fz[k] > m) { m = fz[k]; ip = k }
              for (k = off + 20; k < td; k++) { b += fz[k]; nb++ } b /= nb   # the flight: the unloaded plate
              for (k = n - 500; k < n; k++) w += fz[k]; w /= 500           # standing after the landing
              printf "%d %d %d %.4f %.4f\n", off, td, ip, m - b, (m - b) / w }' "$R/Dual-$j-Fz.txt")
    off=$1; td=$2; ip=$3; a_pk=$4; a_bw=$5
    start=$(awk -v o="$off" 'BEGIN { printf "%.3f", (o + 20) / 1000 }')
    expect_status "$j: import cropped to the flight (--start ${start} s: take-off at sample $off + 20)" 0 \
        "$LANDING" import "$R/Dual-$j-Fz.txt" --rate 1000 --start "$start" --out "$D/$j.log"
    expect_status "$j: replay" 0 "$LANDING" replay "$D/$j.log"
    got=$(sed -n 's/^touchdown: sample \([0-9]*\) .*/\1/p' "$T_TMP/out")
    gt=$(sed -n 's/^peak Fz: .* at +\([0-9.]*\) ms from touchdown/\1/p' "$T_TMP/out")
    r_pk=$(sed -n 's/^peak Fz: *\([0-9.]*\) N = .*/\1/p' "$T_TMP/out")
    r_bw=$(sed -n 's/^peak Fz: .* = \([0-9.]*\) BW .*/\1/p' "$T_TMP/out")
    if awk -v a="$r_pk" -v b="$a_pk" -v c="$r_bw" -v d="$a_bw" 'BEGIN { e = (a - b) / b; f = (c - d) / d
            exit !(a > 0 && c > 0 && e < 0.005 && e > -0.005 && f < 0.005 && f > -0.005) }'
    then pass "$j: peak $r_pk N = $r_bw BW (replay) vs $a_pk N = $a_bw BW (awk: above the flight's mean, over the last 0.5 s standing): within 0.5 %"
    else fail "$j: peak" "replay '$r_pk' N '$r_bw' BW, awk '$a_pk' N '$a_bw' BW"; fi
    if [ -n "$got" ] && [ $((got + off + 20)) -eq "$td" ] && awk -v t="$gt" -v d=$((ip - td)) 'BEGIN { exit !(t - d <= 1 && d - t <= 1) }'
    then pass "$j: landing touchdown at file sample $td and peak at +$gt ms, as awk finds them"
    else fail "$j: touchdown/peak" "replay: td $got (+$off+20) peak +$gt ms; awk: td $td peak +$((ip - td)) ms"; fi
done

# --- C3D: six variants of one trial ------------------------------------------------------
for v in pi pr vi vr si sr; do
    expect_status "Eb015$v.c3d: import" 0 "$LANDING" import "$C/Eb015$v.c3d" --analog "$D/a_$v.csv" --csv "$D/p_$v.csv" --out "$D/e_$v.log"
    cp "$T_TMP/out" "$D/e_$v.out"
done
expect_grep "Eb015vr: read as DEC float" "$D/e_vr.out" 'C3D, DEC, float data, 26 points at 50 Hz, 16 analog channels at 200 Hz'
expect_grep "Eb015si: read as SGI integer" "$D/e_si.out" 'C3D, SGI/MIPS, 16-bit integer data'
CMP=tests/sh/import/csv_cmp.awk
for v in pr vi vr si sr; do
    set -- $(awk -v rel=1e-7 -v abs=1e-9 -f $CMP "$D/a_pi.csv" "$D/a_$v.csv")
    if [ "$1" -eq "$2" ] && [ "$1" -gt 1000 ] && [ "$3" -eq 17 ] && [ "$4" -eq 17 ] && [ "$6" -eq 0 ] && [ "$7" -eq 1 ]
    then pass "Eb015$v: every analog value as Eb015pi's ($(($1 - 1)) rows x $3 columns, largest difference $5)"
    else fail "Eb015$v: analog values differ from Eb015pi" "rows $1 vs $2, columns $3 vs $4, largest difference $5, $6 over 1e-7 relative"; fi
    # markers: the stored precision is the points file's 6 decimals (5e-7 m) plus float32 (< 1.5e-7 m under 2.5 m)
    set -- $(awk -v rel=0 -v abs=1e-6 -f $CMP "$D/e_pi.log.points.csv" "$D/e_$v.log.points.csv")
    if [ "$1" -eq 451 ] && [ "$2" -eq 451 ] && [ "$3" -eq 80 ] && [ "$6" -eq 0 ] && [ "$7" -eq 1 ]
    then pass "Eb015$v: every marker coordinate as Eb015pi's (450 frames x 26 markers, largest difference $5 m, gaps alike)"
    else fail "Eb015$v: markers differ from Eb015pi" "rows $1 vs $2, columns $3 vs $4, largest difference $5, $6 beyond 1e-6 m"; fi
done
# and each variant against an independent reader (tests/sh/import/c3d_read.py: its own parameter
# parser, VAX F floats decoded bit by bit): the absolute values, not only their agreement
for v in pi pr vi vr si sr; do
    if ! info=$($PY tests/sh/import/c3d_read.py "$C/Eb015$v.c3d" "$D/py_$v.csv" "$D/pyp_$v.csv" 2>&1); then
        fail "Eb015$v: the independent reader" "$info"; continue; fi
    # ours prints 9 significant digits (5e-9 relative)
    set -- $(awk -v rel=1e-8 -v abs=1e-12 -f $CMP "$D/py_$v.csv" "$D/a_$v.csv")
    if [ "$1" -eq "$2" ] && [ "$1" -eq 1801 ] && [ "$3" -eq "$4" ] && [ "$6" -eq 0 ] && [ "$7" -eq 1 ]
    then pass "Eb015$v ($info): analog values as the independent reader's ((raw - OFFSET) x SCALE x GEN_SCALE; $(($1 - 1)) rows, largest difference $5)"
    else fail "Eb015$v: analog values against the independent reader" "rows $1 vs $2, columns $3 vs $4, largest difference $5, $6 beyond 1e-8 relative"; fi
    set -- $(awk -v rel=0 -v abs=1e-6 -f $CMP "$D/pyp_$v.csv" "$D/e_$v.log.points.csv")
    if [ "$1" -eq "$2" ] && [ "$1" -eq 451 ] && [ "$3" -eq "$4" ] && [ "$6" -eq 0 ] && [ "$7" -eq 1 ]
    then pass "Eb015$v: markers as the independent reader's (m, gaps where the residual is negative; largest difference $5 m)"
    else fail "Eb015$v: markers against the independent reader" "rows $1 vs $2, columns $3 vs $4, largest difference $5, $6 beyond 1e-6 m"; fi
done
if cmp -s "$D/e_pi.log" "$D/e_sr.log" && cmp -s "$D/e_pi.log" "$D/e_vi.log"; then pass "Eb015: the rig logs of Intel, DEC and SGI are byte-identical"
else fail "Eb015: rig logs differ between processors"; fi
expect_status "Eb015pi: replay of the imported log" 0 "$LANDING" replay "$D/e_pi.log"
expect_grep "Eb015pi: touchdown found" "$T_TMP/out" '^touchdown: sample'
expect_grep "Eb015pi: the sidecar says the rate was resampled" "$D/e_pi.log.ini" '^resampled = linear interpolation from 200 Hz to 1000 Hz'
expect_grep "Eb015pi: markers carried along" "$D/e_pi.log.ini" '^points = 26 markers, 450 frames at 50 Hz in e_pi.log.points.csv'
n_pts=$(head -1 "$D/e_pi.log.points.csv" | awk -F, '{ print NF }')
if [ "$n_pts" -eq $((2 + 26 * 3)) ]; then pass "Eb015pi: points CSV has 26 markers x 3 columns"; else fail "points CSV columns" "$n_pts"; fi
# centre of pressure of plate 1 alone inside the plate (464 x 508 mm) while it carries > 100 N
"$LANDING" import "$C/Eb015pi.c3d" --plate 1 --csv "$D/cop.csv" >/dev/null 2>&1
cop=$(awk -F, 'NR > 1 && $4 > 100 { x = -$6 / $4; y = $5 / $4; n++
        if (x < -0.232 || x > 0.232 || y < -0.254 || y > 0.254) out++ } END { printf "%d %d", n, out }' "$D/cop.csv")
set -- $cop
if [ "$1" -gt 10 ] && [ "$2" -eq 0 ]; then pass "Eb015pi plate 1: the centre of pressure stays on the plate ($1 loaded samples)"
else fail "Eb015pi plate 1: centre of pressure off the plate" "$2 of $1 samples"; fi

# --- C3D: TYPE 2 and TYPE 4 against the sample's documentation (TYPE-4.XLS) --------------
if $PY -c 'import xlrd' 2>/dev/null; then
    $PY tests/sh/import/xls_rows.py "$C/TYPE-4.XLS" "$D" >/dev/null
    for t in 4 2; do
        if [ $t = 4 ]; then cal=$(cat "$D/cal"); else cal=-; fi
        $PY tests/sh/import/c3d_write.py "$D/xls$t.c3d" $t "$(cat "$D/scale$t")" "$cal" "$D/raw.csv"
        expect_status "TYPE $t: the spreadsheet's raw rows through a C3D file" 0 \
            "$LANDING" import "$D/xls$t.c3d" --csv "$D/xls$t.out" --forward +y --sign keep
        # ours: N and N m (bus frame = the plate frame here); the spreadsheet: N and N mm
        res=$(awk -F, 'NR == FNR { for (i = 1; i <= 6; i++) x[FNR, i] = $i; n = FNR; next }
            FNR > 1 { k = FNR - 1; for (i = 1; i <= 6; i++) { o = $(i + 1) * (i > 3 ? 1000 : 1); e = x[k, i]
                d = o - e; if (d < 0) d = -d; m = (e < 0 ? -e : e); r = d / (m > 1 ? m : 1); if (r > mr) mr = r; c++ } }
            END { printf "%d %g", c, mr }' "$D/type$t.csv" "$D/xls$t.out")
        set -- $res
        if [ "$1" -eq $((22 * 6)) ] && awk -v r="$2" 'BEGIN { exit !(r < 1e-5) }'
        then pass "TYPE $t: all 22 x 6 outputs as TYPE-4.XLS states them (largest relative difference $2; float32 storage)"
        else fail "TYPE $t: outputs differ from TYPE-4.XLS" "$1 values, largest relative difference $2"; fi
    done
else
    fail "python3-xlrd is not installed (tools/deps.sh test installs it)"
fi
# the sample files themselves: the vertical force against awk on their channels. Plate frame:
# TYPE 2 F = the scaled FX1 FY1 FZ1; TYPE 4 F_i = sum_j CAL(i, j) ch_j; the ZERO frames 1..10
# (200 samples at 20 a frame) as baseline; then the lab's vertical (z) from the CORNERS as
# the C3D guide numbers them: x = c1 - c2, y = c1 - c4, z = x cross y, y again = z cross x.
# The difference allowed is the CSVs' printing precision (9 digits).
for t in 2 4; do
    expect_status "TYPE-$t.C3D: import" 0 "$LANDING" import "$C/TYPE-$t.C3D" --csv "$D/s$t.csv" --analog "$D/s$t.analog" --sign keep
    "$LANDING" import "$C/TYPE-$t.C3D" --info >"$D/s$t.info" 2>/dev/null
done
expect_grep "TYPE-4.C3D: --info: CAL_MATRIX 6 x 6" "$D/s4.info" 'FORCE_PLATFORM:CAL_MATRIX type 4 dims \[6,6,1\] at byte [0-9]+: 1.52699995 0.0140000004'
for t in 2 4; do
    cal=$(sed -n 's/.*FORCE_PLATFORM:CAL_MATRIX type 4 dims \[6,6,1\] at byte [0-9]*: \(.*\)/\1/p' "$D/s$t.info")
    cor=$(sed -n 's/.*FORCE_PLATFORM:CORNERS type 4 dims \[3,4,1\] at byte [0-9]*: \(.*\)/\1/p' "$D/s$t.info")
    res=$(awk -F, -v t=$t -v cal="$cal" -v cor="$cor" 'BEGIN { split(cal, c, " "); split(cor, q, " ")
            for (d = 1; d <= 3; d++) { x[d] = q[d] - q[3 + d]; y[d] = q[d] - q[9 + d] }
            z[1] = x[2] * y[3] - x[3] * y[2]; z[2] = x[3] * y[1] - x[1] * y[3]; z[3] = x[1] * y[2] - x[2] * y[1]
            nx = sqrt(x[1]^2 + x[2]^2 + x[3]^2); nz = sqrt(z[1]^2 + z[2]^2 + z[3]^2)
            for (d = 1; d <= 3; d++) { x[d] /= nx; z[d] /= nz }
            y[3] = z[1] * x[2] - z[2] * x[1] }
        NR == FNR { if (FNR > 1) { n = FNR - 1; for (j = 1; j <= 6; j++) v[n, j] = $(j + 1) }; next }
        FNR > 1 { ours[FNR - 1] = $4 }
        END { for (k = 1; k <= n; k++) for (i = 1; i <= 3; i++) {
                  f = 0; if (t == 2) f = v[k, i]; else for (j = 1; j <= 6; j++) f += c[i + 6 * (j - 1)] * v[k, j]
                  F[k, i] = f; if (k <= 200) b[i] += f / 200 }
              for (k = 1; k <= n; k++) { lz = x[3] * (F[k, 1] - b[1]) + y[3] * (F[k, 2] - b[2]) + z[3] * (F[k, 3] - b[3])
                  d = lz - ours[k]; if (d < 0) d = -d; if (d > md) md = d; a = lz < 0 ? -lz : lz; if (a > pk) pk = a }
              printf "%g %g %d", md, pk, n }' "$D/s$t.analog" "$D/s$t.csv")
    set -- $res
    if [ -n "$cor" ] && awk -v d="$1" -v p="$2" 'BEGIN { exit !(p > 100 && d < 1e-3) }'
    then pass "TYPE-$t.C3D: vertical force as awk computes it from the channels, ZERO and CORNERS ($3 samples, largest difference $1 N of a $2 N peak)"
    else fail "TYPE-$t.C3D: vertical force against awk" "difference $1 N, peak $2 N, corners '$cor'"; fi
done
expect_status "FP1.C3D (TYPE 3, Kistler, 8 channels): import" 0 "$LANDING" import "$C/FP1.C3D" --csv "$D/k.csv" --analog "$D/k.analog" --sign keep
res=$(awk -F, 'NR == FNR { if (FNR > 1) { v[FNR - 1] = $8 + $9 + $10 + $11; n = FNR - 1 }; next }
    FNR > 1 { d = v[FNR - 1] - (-$4); if (d < 0) d = -d; if (d > md) md = d; a = $4 < 0 ? -$4 : $4; if (a > pk) pk = a }
    END { printf "%g %g", md, pk }' "$D/k.analog" "$D/k.csv")
set -- $res
if awk -v d="$1" -v p="$2" 'BEGIN { exit !(p > 100 && d < 1e-3) }'; then pass "FP1.C3D: Fz = fz1 + fz2 + fz3 + fz4 (difference $1 N, peak $2 N)"
else fail "FP1.C3D: TYPE 3 Fz" "difference $1, peak $2"; fi
expect_grep "FP1.C3D: says its ORIGIN gives no sensor offsets" "$T_TMP/out" 'TYPE 3'
# the channels the plate checks above started from, against the independent reader
for s in TYPE-2.C3D:s2.analog TYPE-4.C3D:s4.analog FP1.C3D:k.analog; do
    f=${s%%:*}; ours=$D/${s#*:}
    if ! info=$($PY tests/sh/import/c3d_read.py "$C/$f" "$D/py_$f.csv" "$D/pyp_$f.csv" 2>&1); then
        fail "$f: the independent reader" "$info"; continue; fi
    set -- $(awk -v rel=1e-8 -v abs=1e-12 -f $CMP "$D/py_$f.csv" "$ours")
    if [ "$1" -eq "$2" ] && [ "$1" -gt 1000 ] && [ "$3" -eq "$4" ] && [ "$6" -eq 0 ] && [ "$7" -eq 1 ]
    then pass "$f ($info): every analog channel as the independent reader's ($(($1 - 1)) rows x $(($3 - 1)) channels, largest difference $5)"
    else fail "$f: analog values against the independent reader" "rows $1 vs $2, columns $3 vs $4, largest difference $5, $6 beyond 1e-8 relative"; fi
done

# --- C3D: truncated and corrupted ----------------------------------------------------------
bad_case() { # NAME FILE: exit 1, a byte offset in the message, no crash
    "$LANDING" import "$2" --out "$D/bad.log" >"$D/bad.out" 2>"$D/bad.err"
    rc=$?
    if [ $rc -eq 1 ] && grep -q 'byte offset [0-9]' "$D/bad.err"; then pass "$1: $(head -c 150 "$D/bad.err")"
    else fail "$1" "exit $rc" "$(head -c 300 "$D/bad.err")"; fi
}
for n in 300 512 700 1100 2048 60000 156000; do
    head -c $n "$C/Eb015pi.c3d" >"$D/trunc$n.c3d"
    bad_case "Eb015pi truncated to $n bytes" "$D/trunc$n.c3d"
done
$PY - "$C/Eb015pi.c3d" "$D" <<'PYEOF'
import sys
src, d = sys.argv[1], sys.argv[2]
b = bytearray(open(src, 'rb').read())
ps = (b[0] - 1) * 512
def put(name, at, val):
    c = bytearray(b); c[at:at + len(val)] = val; open(d + '/' + name + '.c3d', 'wb').write(c)
put('procbyte', ps + 3, bytes([99]))                  # processor byte not 84..86
put('pblock', 0, bytes([200]))                        # parameter block beyond the file
put('nblocks', ps + 2, bytes([250]))                  # parameter section longer than the file
put('rectype', ps + 4 + 2 + abs(b[ps + 4]) + 2 + 1, bytes([3]))  # a record's type byte (first group: its description length)
# the first parameter record's next-offset pointing far past the section
at = ps + 4
while True:
    n = b[at] if b[at] < 128 else 256 - b[at]
    g = b[at + 1] if b[at + 1] < 128 else b[at + 1] - 256
    off = at + 2 + n
    if g > 0:
        put('nextoff', off, (30000).to_bytes(2, 'little', signed=True))
        put('ptype', off + 2, bytes([7]))
        put('pdims', off + 3, bytes([9]))
        break
    at = off + int.from_bytes(b[off:off + 2], 'little', signed=True)
put('datastart', 16, (4000).to_bytes(2, 'little'))      # header data block beyond the file
PYEOF
for k in procbyte pblock nblocks nextoff ptype pdims; do bad_case "Eb015pi corrupted: $k" "$D/$k.c3d"; done
"$LANDING" import "$D/datastart.c3d" --out "$D/bad.log" >/dev/null 2>"$D/bad.err"; rc=$?
if [ $rc -eq 0 ] || { [ $rc -eq 1 ] && grep -q 'byte offset' "$D/bad.err"; }; then pass "Eb015pi: header data block corrupted: POINT:DATA_START is used, or a located error (exit $rc)"
else fail "header data block corrupted" "exit $rc $(head -c 200 "$D/bad.err")"; fi
head -c 0 /dev/null >"$D/empty.c3d"
"$LANDING" import "$D/empty.c3d" --out "$D/bad.log" >/dev/null 2>"$D/bad.err"; rc=$?
if [ $rc -eq 1 ] && [ -s "$D/bad.err" ]; then pass "an empty file: exit 1, $(head -c 100 "$D/bad.err")"; else fail "empty file" "exit $rc"; fi

# --- text forms ------------------------------------------------------------------------------
printf 'time,FzA,FzB\r\n0.000,1,2\r\n0.002,3,4\r\n0.004,5,6\r\n' >"$D/c.csv"
expect_status "CSV with CRLF, comma and a time column (500 Hz)" 0 "$LANDING" import "$D/c.csv" --csv "$D/c.out" --out "$D/c.log"
expect_grep "CSV: rate from the time column" "$D/c.log.ini" '^file_rate_hz = 500 '
expect_grep "CSV: resampled to 1 kHz" "$D/c.log.ini" '^resampled = linear interpolation from 500 Hz'
if [ "$(sed -n 3p "$D/c.out" | cut -d, -f4)" = "7" ]; then pass "CSV: plates summed (3 + 4 = 7 N)"; else fail "CSV sum" "$(sed -n 3p "$D/c.out")"; fi
printf 'time\tFz\n0.000\t1\n0.001\t2x\n0.002\t3\n0.003\tnan\n' >"$D/bad.txt"
expect_status "a bad number: refused" 1 "$LANDING" import "$D/bad.txt" --out "$D/b.log"
expect_grep "a bad number: at file:line:column" "$T_TMP/err" 'bad.txt:3: column 2: .2x. is not a number'
expect_grep "a non-finite number: at its line" "$T_TMP/err" 'bad.txt:5: column 2: .nan. is not a finite number'
printf 'time\tFz\n0.000\t1\n0.001\t2\n0.003\t3\n' >"$D/gap.txt"
expect_status "a time column with a gap: refused" 1 "$LANDING" import "$D/gap.txt" --out "$D/b.log"
expect_grep "a gap in time: at its line" "$T_TMP/err" 'gap.txt:4: time step'
# an OpenSim external-loads file with two plates: plate 2 with a centre of pressure 0.1 m ahead of the origin
{
    printf 'loads.mot\nversion=1\nnRows=4\nnColumns=19\ninDegrees=yes\nendheader\n'
    printf 'time\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz\t'
    printf '1_ground_force_vx\t1_ground_force_vy\t1_ground_force_vz\t1_ground_force_px\t1_ground_force_py\t1_ground_force_pz\t'
    printf 'ground_torque_x\tground_torque_y\tground_torque_z\t1_ground_torque_x\t1_ground_torque_y\t1_ground_torque_z\n'
    for k in 0 1 2 3; do
        printf '0.00%d\t10\t500\t0\t0\t0\t0\t-20\t300\t5\t0.1\t0\t0.2\t0\t1.5\t0\t0\t0\t0\n' $k
    done
} >"$D/loads.mot"
expect_status "OpenSim .mot, two plates summed" 0 "$LANDING" import "$D/loads.mot" --csv "$D/m.csv" --out "$D/m.log"
row=$(sed -n 2p "$D/m.csv")
# bus: x = forward (OpenSim x) x up (y) = OpenSim z; y = OpenSim x; z = OpenSim y
set -- $(echo "$row" | awk -F, '{ print $2, $3, $4, $7 }')
if [ "$1" = "5" ] && [ "$2" = "-10" ] && [ "$3" = "800" ]; then pass "OpenSim .mot: summed forces in the bus frame (x = vz, y = vx, z = vy)"
else fail "OpenSim .mot: forces" "$row"; fi
# moment about the origin, OpenSim frame: plate 2 p = (0.1, 0, 0.2), F = (-20, 300, 5): p x F = (0*5 - 0.2*300, 0.2*(-20) - 0.1*5, 0.1*300 - 0) = (-60, -4.5, 30); plus torque (0, 1.5, 0)
mz_bus=$(echo "$row" | awk -F, '{ print $7 }')
if [ "$mz_bus" = "-3" ]; then pass "OpenSim .mot: moment about the origin = p x F + torque, bus z (= OpenSim y: -4.5 + 1.5)"
else fail "OpenSim .mot: moment" "$row"; fi
expect_status "OpenSim .mot, --plate 2" 0 "$LANDING" import "$D/loads.mot" --plate 2 --csv "$D/m2.csv"
if [ "$(sed -n 2p "$D/m2.csv" | cut -d, -f4)" = "300" ]; then pass "OpenSim .mot: plate 2 alone (300 N)"; else fail "--plate 2" "$(sed -n 2p "$D/m2.csv")"; fi
expect_status "OpenSim .mot, --plate 3: refused" 1 "$LANDING" import "$D/loads.mot" --plate 3 --csv "$D/m3.csv"
# the header's counts are the file's: a file cut short (the last row lost), a column too many in
# the header, a count that is not a number: refused at the header's line
head -n -1 "$D/loads.mot" >"$D/short.mot"
expect_status "OpenSim .mot cut short (nRows=4, 3 rows): refused" 1 "$LANDING" import "$D/short.mot" --csv "$D/x.csv"
expect_grep "cut short: at the nRows line, with both counts" "$T_TMP/err" 'short.mot:3: the header says 4 row\(s\), the file has 3 \(cut short, or rows lost\)'
sed 's/^nColumns=19/nColumns=20/' "$D/loads.mot" >"$D/cols.mot"
expect_status "OpenSim .mot with nColumns=20 for 19 columns: refused" 1 "$LANDING" import "$D/cols.mot" --csv "$D/x.csv"
expect_grep "nColumns: at its line" "$T_TMP/err" 'cols.mot:4: the header says 20 column\(s\), the file has 19'
sed 's/^nRows=4/nRows=four/' "$D/loads.mot" >"$D/nan.mot"
expect_status "OpenSim .mot with nRows=four: refused" 1 "$LANDING" import "$D/nan.mot" --csv "$D/x.csv"
expect_grep "nRows=four: at its line" "$T_TMP/err" "nan.mot:3: the header's row or column count is not a whole number"
# --- diagnose on an imported trial, its sidecar completed ----------------------------------------
# A stored (SYNTHETIC) trial's plate frames written as an OpenSim external-loads .mot by awk
# from rig-check's decode (bus y -> vx, z -> vy, x -> vz; moments as torques, p = 0), imported,
# its sidecar completed with the keys the importer says diagnose needs (copied from the stored
# trial's own sidecar): diagnose must reach the same verdict and gaps as on the stored trial.
T=data/trials/recorded/tsukahara.log
"${BUILD:-build}/tools/rig-check" decode "$T" | awk -F, 'BEGIN { OFS = "\t"; n = 0 }
    $2 == 256 { fx = $3; fy = $4; fz = $5; have = 1 }
    $2 == 257 && have { r[n] = sprintf("%.3f\t%s\t%s\t%s\t0\t0\t0\t%.1f\t%.1f\t%.1f", n / 1000, fy, fz, fx, $4, $5, $3); n++; have = 0 }
    END { print "plate.mot"; print "version=1"; print "nRows=" n; print "nColumns=10"; print "inDegrees=no"; print "endheader"
          print "time", "ground_force_vx", "ground_force_vy", "ground_force_vz", "ground_force_px", "ground_force_py",
                "ground_force_pz", "ground_torque_x", "ground_torque_y", "ground_torque_z"
          for (i = 0; i < n; i++) print r[i] }' >"$D/plate.mot"
expect_status "a stored trial's plate as a .mot: import" 0 "$LANDING" import "$D/plate.mot" --out "$D/ts.log"
awk '/^\[recording\]/ { f = 1; next } /^\[/ { f = 0 }
     f && /^(kind|data_trial|touchdown_t_us|mp_on_plate_y_m|pre_touchdown_s|duration_s|sigma_[a-z_]*) =/' "$T.ini" >>"$D/ts.log.ini"
sed -n '/^\[touchdown\]/,$p' "$T.ini" >>"$D/ts.log.ini"
expect_status "diagnose on the imported trial, sidecar completed" 0 "$LANDING" diagnose --trial "$D/ts.log" --threads 2 --out "$D/dgi"
cp "$T_TMP/out" "$D/dgi.out"
expect_grep "diagnose: the imported trial has no EMG and says so" "$D/dgi.out" 'no EMG to time against the model'
expect_status "diagnose on the stored trial" 0 "$LANDING" diagnose --trial "$T" --threads 2 --out "$D/dgo"
cp "$T_TMP/out" "$D/dgo.out"
gaps() { sed -n '/^## 3\. Before and after/,/^## /p' "$1" | awk -F'|' 'NF > 5 && $2 !~ /trial|---/ { print $3, $4, $5, $6 }'; }
verdict() { grep -E '^(Nothing is missing|Missing|Nothing more is added)' "$1" | sed 's/ts\.log\|tsukahara\.log/TRIAL/g'; }
if [ "$(gaps "$D/dgi.out" | wc -l)" -ge 4 ] && [ "$(gaps "$D/dgi.out")" = "$(gaps "$D/dgo.out")" ] && [ -n "$(verdict "$D/dgo.out")" ] &&
   [ "$(verdict "$D/dgi.out")" = "$(verdict "$D/dgo.out")" ]
then pass "diagnose: the imported trial's gaps per channel and verdict are the stored trial's ($(gaps "$D/dgi.out" | tail -1 | tr -s ' '))"
else fail "diagnose: imported and stored trial differ" "imported: $(gaps "$D/dgi.out" | tr '\n' ';')" "stored: $(gaps "$D/dgo.out" | tr '\n' ';')" \
    "$(verdict "$D/dgi.out" | head -c 300)" "$(verdict "$D/dgo.out" | head -c 300)"; fi
finish
