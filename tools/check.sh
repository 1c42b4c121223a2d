#!/bin/sh
# tools/check.sh — `make check`: static analysis and the tests under
# sanitizers. Fails on any cppcheck warning, any gcc -fanalyzer finding or any
# sanitizer report. The MISRA C:2012 addon runs as a REPORT (rule counts in
# build/check/misra-summary.txt): the core is not claimed MISRA-compliant,
# see docs/CHECK.md for the rule counts and the deviations we accept and why.
set -u
OUT=build/check
mkdir -p "$OUT"
status=0
SRC_DIRS="core hal host tests/target" # tests/target: the Cortex-M start-up and scenarios (cppcheck only: gcc -fanalyzer below needs a host build)

echo "== cppcheck (warnings are errors)"
# shellcheck disable=SC2086
cppcheck --quiet --std=c99 --enable=warning,portability,performance --inline-suppr \
    --error-exitcode=1 --suppressions-list=tools/cppcheck-suppressions.txt \
    -D__GNUC__ -I . $SRC_DIRS 2>"$OUT/cppcheck.txt"
if [ $? -ne 0 ] || [ -s "$OUT/cppcheck.txt" ]; then
    echo "cppcheck findings:"; cat "$OUT/cppcheck.txt"; status=1
else
    echo "cppcheck: clean"
fi

echo "== cppcheck MISRA C:2012 addon on core/ (report)"
cppcheck --quiet --std=c99 --addon=misra -I core core 2>"$OUT/misra.txt"
grep -oE 'misra-c2012-[0-9]+\.[0-9]+' "$OUT/misra.txt" | sort | uniq -c | sort -rn >"$OUT/misra-summary.txt"
echo "MISRA report: $(wc -l <"$OUT/misra.txt") lines, rules hit (count rule):"
sed 's/^/   /' "$OUT/misra-summary.txt"

echo "== gcc -fanalyzer"
: >"$OUT/analyzer.txt"
for f in $(find core hal host -name '*.c' | sort); do
    for mode in "" "-DLM_REAL_DOUBLE"; do
        gcc -std=c99 -D_DEFAULT_SOURCE -I. $mode -fanalyzer -Wall -Wextra -O1 -c "$f" -o /dev/null 2>>"$OUT/analyzer.txt"
    done
done
if grep -q 'warning:' "$OUT/analyzer.txt"; then
    echo "analyzer findings:"; grep -A3 'warning:' "$OUT/analyzer.txt" | head -n 80; status=1
else
    echo "gcc -fanalyzer: clean"
fi

echo "== tests under AddressSanitizer + UndefinedBehaviorSanitizer"
SAN="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
if make --no-print-directory BUILD=build/asan OPT="$SAN" test-unit >"$OUT/asan.txt" 2>&1; then
    tail -n 1 "$OUT/asan.txt"
else
    echo "sanitizer test run failed:"; grep -E 'FAIL|ERROR|runtime error' "$OUT/asan.txt" | head -n 40
    tail -n 3 "$OUT/asan.txt"; status=1
fi
if grep -qE 'runtime error|AddressSanitizer' "$OUT/asan.txt"; then
    echo "sanitizer reports found"; status=1
fi
[ $status -eq 0 ] && echo "check: clean" || echo "check: FAILED"
exit $status
