# tests/sh/lib.inc (sourced, not a test itself) — helpers for shell tests: named cases, a final
# "N passed, N failed" line, and a non-zero exit on any failure.
T_PASS=0
T_FAIL=0
BUILD=${BUILD:-build}
LANDING=${LANDING:-$BUILD/landing}
T_TMP=$(mktemp -d)
trap 'rm -rf "$T_TMP"' EXIT

pass() { T_PASS=$((T_PASS + 1)); echo "ok   $1"; }
fail() { T_FAIL=$((T_FAIL + 1)); echo "FAIL $1"; shift; for l in "$@"; do echo "  $l"; done; }

# expect_status NAME WANT_STATUS CMD... : run, capture output in $T_TMP/out, $T_TMP/err
expect_status() {
    name=$1; want=$2; shift 2
    "$@" >"$T_TMP/out" 2>"$T_TMP/err"
    got=$?
    if [ "$got" -eq "$want" ]; then pass "$name"; else
        fail "$name" "exit $got, wanted $want: $*" "$(head -c 600 "$T_TMP/err")"; fi
}

# expect_grep NAME FILE REGEX
expect_grep() {
    if grep -Eq "$3" "$2"; then pass "$1"; else fail "$1" "no line matching /$3/ in:" "$(head -c 800 "$2")"; fi
}

finish() {
    echo "$T_PASS passed, $T_FAIL failed"
    [ "$T_FAIL" -eq 0 ]
}
