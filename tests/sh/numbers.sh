#!/bin/sh
# tests/sh/numbers.sh — numbers people type (issue 15 item 10): on the command
# line, in effect arguments and in data files, "1e-400" is reported as too
# small to represent (it was "not a finite number" / "not a number"), "0xA9"
# is not a number, and nothing that is not a number is read as one.
. tests/sh/lib.inc
R=data/trials/recorded/handspring.log
expect_status "option: 1e-400 is a usage error" 2 "$LANDING" replay "$R" --threshold-n 1e-400
expect_grep "option: 1e-400 is named too small" "$T_TMP/err" "'1e-400' is too small to represent"
expect_status "option: 0xA9 is a usage error" 2 "$LANDING" replay "$R" --threshold-n 0xA9
expect_grep "option: 0xA9 is not a number" "$T_TMP/err" "not '0xA9'"
expect_status "option list: 1e400 in a list is a usage error" 2 "$LANDING" replay "$R" --mvc-uv 1,2,1e400,4,5,6
expect_grep "option list: the value and why" "$T_TMP/err" "value 3 of '1,2,1e400,4,5,6' is too large"
expect_status "effect argument: 1e-400" 2 "$LANDING" synth --out "$T_TMP/x.log" --effect shock_delay=1e-400
expect_grep "effect argument: too small, not 'not a number'" "$T_TMP/err" "parameter 1 \(delay_ms\) is too small to represent"
if grep -q "not a finite number" "$T_TMP/err"; then fail "effect argument: still 'not a finite number'"
else pass "effect argument: not called 'not a finite number'"; fi
expect_status "effect argument: 0xA9" 2 "$LANDING" synth --out "$T_TMP/x.log" --effect shock_delay=0xA9
mkdir -p "$T_TMP/data/data/rig"
sed 's/^threshold_n = .*/threshold_n = 0x19 ; test: hex/' data/rig/handspring-ramps.ini >"$T_TMP/hex.ini"
expect_status "data file: 0x19 is refused" 1 "$LANDING" rig --offline "$R" --profile "$T_TMP/hex.ini"
expect_grep "data file: at its line, not a number" "$T_TMP/err" "hex.ini:[0-9]+: error: 'threshold_n' must be a number, got '0x19'"
sed 's/^threshold_n = .*/threshold_n = 1e-400 ; test: underflow/' data/rig/handspring-ramps.ini >"$T_TMP/tiny.ini"
expect_status "data file: 1e-400 is refused" 1 "$LANDING" rig --offline "$R" --profile "$T_TMP/tiny.ini"
expect_grep "data file: named too small" "$T_TMP/err" "tiny.ini:[0-9]+: error: 'threshold_n' = '1e-400' is too small to represent"
finish
