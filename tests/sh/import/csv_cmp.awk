# tests/sh/import/csv_cmp.awk — two CSV tables compared value by value (import.sh).
#   awk -v rel=R -v abs=A -f csv_cmp.awk A.csv B.csv
# A value differs when |a - b| > rel |b| + abs; an empty field must be empty in both.
# Prints "ROWS_A ROWS_B COLUMNS_A COLUMNS_B LARGEST_DIFFERENCE N_DIFFERING SAME_HEADER(1/0)".
BEGIN { FS = "," }
NR == FNR { if (FNR == 1) h = $0; for (i = 1; i <= NF; i++) a[FNR, i] = $i; na = FNR; ca = NF; next }
FNR == 1 { he = ($0 == h); cb = NF }
FNR > 1 { nb = FNR
    for (i = 1; i <= NF || i <= ca; i++) { x = a[FNR, i]; y = $i
        if ((x == "") != (y == "")) { bad++; continue }
        if (x == "") continue
        d = x - y; if (d < 0) d = -d; m = (y < 0 ? -y : y)
        if (d > rel * m + abs) bad++
        if (d > md) md = d } }
END { printf "%d %d %d %d %g %d %d\n", na, nb, ca, cb, md, bad + 0, he + 0 }
