#!/bin/sh
# tests/fuzz/run.sh TARGET... — run each libFuzzer target for FUZZ_SECONDS
# (default 30) from its seed corpus (tests/fuzz/corpus/TARGET, copied to
# $BUILD/fuzz/corpus-TARGET so new inputs stay out of the tree). Prints the
# executions of each target and ends with "fuzz: N passed, N failed".
BUILD=${BUILD:-build}
SECS=${FUZZ_SECONDS:-30}
pass=0
fail=0
for t in "$@"; do
    bin=$BUILD/fuzz/fuzz_$t
    corpus=$BUILD/fuzz/corpus-$t
    log=$BUILD/fuzz/fuzz_$t.log
    mkdir -p "$corpus" "$BUILD/fuzz/crashes-$t"
    [ -d "tests/fuzz/corpus/$t" ] && cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null
    # data files and profiles are longer than frame streams: their seeds are whole files
    # C3D: the seeds are whole short files (header, 9-block parameter section, a few frames: 7808 bytes)
    case $t in ini|model_spec|profile|c3d) maxlen=8192 ;; *) maxlen=4096 ;; esac
    "$bin" -max_total_time="$SECS" -max_len="$maxlen" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$BUILD/fuzz/crashes-$t/" "$corpus" >"$log" 2>&1
    rc=$?
    execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
    rate=$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}')
    if [ "$rc" -eq 0 ]; then
        echo "ok   fuzz_$t: ${SECS} s, ${execs:-?} executions (${rate:-?}/s), no finding"
        pass=$((pass + 1))
    else
        echo "FAIL fuzz_$t: exit $rc after ${execs:-?} executions; see $log and $BUILD/fuzz/crashes-$t/"
        grep -E 'ERROR|SUMMARY|deadly' "$log" | head -n 5 | sed 's/^/    /'
        fail=$((fail + 1))
    fi
done
echo "fuzz: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
