#!/bin/sh
# tests/run.sh — run every test program and test script, add up their
# "N passed, N failed" lines, print the total as the last line, and exit
# non-zero if anything failed (a program that crashes or prints no summary
# counts as one failure).
BUILD=${BUILD:-build}
total_pass=0
total_fail=0
log_dir="$BUILD/test-logs"
mkdir -p "$log_dir"

run_one() {
    name=$1
    shift
    log="$log_dir/$name.log"
    start=$(date +%s)
    "$@" >"$log" 2>&1
    rc=$?
    end=$(date +%s)
    summary=$(grep -E '[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
    if [ -z "$summary" ]; then
        echo "FAIL $name: no summary line (exit $rc); log: $log"
        tail -n 20 "$log" | sed 's/^/    /'
        total_fail=$((total_fail + 1))
        return
    fi
    p=$(echo "$summary" | sed -E 's/^(.*[^0-9])?([0-9]+) passed, ([0-9]+) failed.*/\2/')
    f=$(echo "$summary" | sed -E 's/^(.*[^0-9])?([0-9]+) passed, ([0-9]+) failed.*/\3/')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        f=1  # crashed or failed after printing a clean summary
    fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    if [ "$f" -ne 0 ]; then
        echo "FAIL $name: $p passed, $f failed ($((end - start)) s); log: $log"
        grep -E '^(FAIL|  )' "$log" | head -n 30 | sed 's/^/    /'
    else
        echo "ok   $name: $p passed ($((end - start)) s)"
    fi
}

for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    case "$t" in *.d) continue ;; esac
    run_one "$(basename "$t")" "$t"
done
for s in tests/sh/*.sh; do
    [ -f "$s" ] || continue
    run_one "$(basename "$s" .sh)" sh "$s"
done
for extra in $EXTRA_TESTS; do
    run_one "$(basename "$extra")" sh "$extra"
done
echo "$total_pass passed, $total_fail failed"
[ "$total_fail" -eq 0 ]
