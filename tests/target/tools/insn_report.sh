#!/bin/sh
# tests/target/tools/insn_report.sh LABEL FILE [LIMIT] — summarise per-step
# instruction counts (one number per line, '#' lines ignored; the format
# written by tools/qemu-plugin/insn_count.c): steps, mean, min, max (with
# the 0-based step index where each first occurs), max/min, the most common
# counts, and whether max/min <= LIMIT (default 1.10, the project's
# deterministic-time claim).
label=$1
file=$2
limit=${3:-1.10}
awk -v label="$label" -v limit="$limit" '
/^#/ { next }
NF == 0 { next }
{
    v = $1 + 0
    if (n == 0 || v < min) { min = v; imin = n }
    if (n == 0 || v > max) { max = v; imax = n }
    sum += v
    freq[v]++
    n++
}
END {
    if (n == 0) { printf "%s: no records\n", label; exit 1 }
    ratio = max / min
    printf "%s: steps %d  insns/step mean %.1f  min %d (step %d)  max %d (step %d)  max/min %.4f  -> %s (limit %s)\n",
        label, n, sum / n, min, imin, max, imax, ratio, (ratio <= limit + 0 ? "within" : "EXCEEDS"), limit
    # the five most common counts
    k = 0
    for (v in freq) { vals[++k] = v }
    for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++)
        if (freq[vals[j]] > freq[vals[i]]) { t = vals[i]; vals[i] = vals[j]; vals[j] = t }
    printf "%s:   %d distinct counts; most common:", label, k
    for (i = 1; i <= k && i <= 5; i++) printf " %d x%d", vals[i], freq[vals[i]]
    printf "\n"
}' "$file"
