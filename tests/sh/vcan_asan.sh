#!/bin/sh
# tests/sh/vcan_asan.sh — the HAL unit tests again, built with ASan and
# UBSan (build/asan/test_hal_*, see the Makefile's HAL block). Any sanitizer
# report aborts the program, which counts as a failure. (Named vcan_* with
# the HAL's other shell tests.)
BUILD=${BUILD:-build}
pass=0
fail=0
found=0
for t in "$BUILD"/asan/test_hal_*; do
    [ -x "$t" ] || continue
    case "$t" in *.d) continue ;; esac
    found=1
    out=$(ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 "$t" 2>&1)
    rc=$?
    if [ "$rc" -eq 0 ]; then
        echo "ok   $(basename "$t") under ASan+UBSan: $(echo "$out" | tail -n 1)"
        pass=$((pass + 1))
    else
        echo "FAIL $(basename "$t") under ASan+UBSan (exit $rc)"
        echo "$out" | grep -E 'FAIL|ERROR|runtime error|SUMMARY' | head -n 10 | sed 's/^/    /'
        fail=$((fail + 1))
    fi
done
[ "$found" -eq 1 ] || { echo "FAIL no ASan test binaries in $BUILD/asan (make hal-asan)"; fail=1; }
echo "vcan_asan: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
