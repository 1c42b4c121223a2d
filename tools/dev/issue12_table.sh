#!/bin/sh
# tools/dev/issue12_table.sh [LANDING] — issue 12's acceptance lines, measured: model 3, the
# four vaults, `simulate --trial T --model 3 --format csv` (Appendix K activations, the trial
# data's identified touchdown), each printed thesis value against ours with the issue's
# tolerance: peak VGRF +-15 %; peak HGRF with the thesis's sign and +-40 %; end CoM vertical
# velocity +-0.5 m/s; JRFs +-30 %; extensor forces +-30 %; shank and thigh torques +-50 %.
# A row only where the thesis prints the value. Ends "within: N of M".
L=${1:-build/landing}
echo "| vault | quantity | thesis | ours | tolerance | error / tolerance | within |"
echo "|---|---|---:|---:|---|---:|---|"
for t in front-somersault back-somersault handspring tsukahara; do
    "$L" simulate --trial "$t" --model 3 --format csv | awk -F, -v t="$t" '
        function row(q, th, us, tol, kind,   e, r, ok) {
            if (kind == "abs") { e = us - th; if (e < 0) e = -e; r = e / tol }
            else { e = (us - th) / th; if (e < 0) e = -e; r = e / tol }
            ok = r <= 1.0
            if (kind == "sign" && ((th < 0) != (us < 0))) ok = 0
            printf "| %s | %s | %g | %.4g | %s | %.2f | %s |\n", t, q, th, us, \
                kind == "abs" ? "+-" tol " m/s" : (kind == "sign" ? "+-" tol * 100 " %, sign" : "+-" tol * 100 " %"), r, ok ? "yes" : "**no**"
            n++; w += ok
        }
        NR > 1 && $2 != "" {
            if ($1 == "peak_vgrf_n") row("peak VGRF", $2, $3, 0.15, "rel")
            else if ($1 == "peak_hgrf_n") row("peak HGRF (signed)", $2, $3, 0.40, "sign")
            else if ($1 == "end_com_vy_mps") row("end CoM vy (m/s)", $2, $3, 0.5, "abs")
            else if ($1 ~ /^peak_(ankle|knee|hip)_jrf_n$/) { q = $1; sub(/^peak_/, "", q); sub(/_jrf_n$/, "", q); row(q " JRF", $2, $3, 0.30, "rel") }
            else if ($1 ~ /^peak_(ankle|knee|hip)_ext_force_n$/) { q = $1; sub(/^peak_/, "", q); sub(/_ext_force_n$/, "", q); row(q " extensor force", $2, $3, 0.30, "rel") }
            else if ($1 == "peak_shank_torque_nm") row("shank torque", $2, $3, 0.50, "rel")
            else if ($1 == "peak_thigh_torque_nm") row("thigh torque", $2, $3, 0.50, "rel")
        }
        END { printf "%d %d\n", w, n > "/dev/stderr" }'
done 2>/tmp/issue12_counts.$$
awk '{ w += $1; n += $2 } END { printf "\nwithin: %d of %d\n", w, n }' /tmp/issue12_counts.$$
rm -f /tmp/issue12_counts.$$
