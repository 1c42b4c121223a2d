#!/bin/sh
# tests/target/tools/insn_gm_table.sh DIR [LIMIT] — the deterministic-time table of
# the gymnast landings: per CPU and actuator model, the per-step instruction
# counts of all steps of all four landings together (files DIR/CPU-gm_*_mN.txt
# written by bench_insn.sh, one count per line), their mean, min and max with
# the landing and 0-based step where each first occurs, and max/min against
# LIMIT (default 1.10, issue 3's acceptance). Exit status 1 only if records
# are missing; a ratio above LIMIT is reported (EXCEEDS), not an error.
dir=$1
limit=${2:-1.10}
status=0
printf '%-4s %-5s %6s %12s %10s %10s %8s  %s\n' cpu model steps "insn/step" min max max/min "where (max; min)"
for cpu in m4 m3; do
    for m in 1 2 3; do
        files=$(ls "$dir/$cpu"-gm_*_m"$m".txt 2>/dev/null)
        if [ -z "$files" ]; then
            continue
        fi
        # shellcheck disable=SC2086 # one argument per file is intended
        awk -v cpu="$cpu" -v m="$m" -v limit="$limit" '
        FNR == 1 { k = 0; name = FILENAME; sub(/.*\/[^-]*-gm_/, "", name); sub(/_m[0-9]\.txt$/, "", name); nf++ }
        /^#/ || NF == 0 { next }
        { v = $1 + 0
          if (n == 0 || v < min) { min = v; wmin = name " step " k }
          if (n == 0 || v > max) { max = v; wmax = name " step " k }
          sum += v; n++; k++ }
        END {
            if (n == 0) { printf "%-4s %-5s no records\n", cpu, m; exit 1 }
            r = max / min
            printf "%-4s %-5s %6d %12.1f %10d %10d %8.4f  %s; %s  (%d landings) -> %s\n", cpu, m, n, sum / n,
                min, max, r, wmax, wmin, nf, (r <= limit + 0 ? "within " limit : "EXCEEDS " limit)
        }' $files || status=1
    done
done
exit $status
