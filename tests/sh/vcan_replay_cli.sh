#!/bin/sh
# tests/sh/vcan_replay_cli.sh — `landing replay` end to end on synthetic
# trials (clean and damaged): summary, located conditions, exit codes,
# --csv and --record. (Named vcan_* with the HAL's other shell tests.)
BUILD=${BUILD:-build}
L=$BUILD/landing
SYNTH=$BUILD/tools/rig-synth
T=$(mktemp -d)
pass=0
fail=0
check() { # check NAME COMMAND...
    name=$1
    shift
    if "$@"; then
        echo "ok   $name"
        pass=$((pass + 1))
    else
        echo "FAIL $name"
        fail=$((fail + 1))
    fi
}
status_is() { # status_is N COMMAND...
    want=$1
    shift
    "$@" >/dev/null 2>&1
    [ $? -eq "$want" ]
}

$SYNTH --seconds 10 --touchdown-s 5 "$T/clean.log" || { echo "rig-synth failed"; echo "0 passed, 1 failed"; exit 1; }

check "--help exits 0" status_is 0 "$L" replay --help
check "no LOG is a usage error (2)" status_is 2 "$L" replay
check "an unknown option is a usage error (2)" status_is 2 "$L" replay --bogus "$T/clean.log"
check "a bad --mvc-uv is a usage error (2)" status_is 2 "$L" replay --mvc-uv 1,2,3 "$T/clean.log"
check "a missing file fails (1)" status_is 1 "$L" replay "$T/nonexistent.log"
check "the sidecar says the trial is synthetic" grep -q "SYNTHETIC DATA - NOT A MEASUREMENT" "$T/clean.log.txt"

"$L" replay --csv "$T/clean.csv" --record "$T/rerecorded.log" --strict "$T/clean.log" >"$T/clean.out" 2>"$T/clean.err"
rc=$?
check "clean trial: exit 0 with --strict, nothing on stderr" test "$rc" -eq 0 -a ! -s "$T/clean.err"
check "clean trial: 40000 frames, 10000 complete samples, no gaps" \
    grep -q "samples:  10000 (10000 complete, 0 incomplete); 0 missing in 0 gap(s)" "$T/clean.out"
check "clean trial: touchdown at sample 5000" grep -q "touchdown: sample 5000 " "$T/clean.out"
check "clean trial: --csv has a header and 10000 rows" test "$(wc -l <"$T/clean.csv")" -eq 10001
check "clean trial: --record rewrites the log byte for byte" cmp -s "$T/clean.log" "$T/rerecorded.log"

# damage: a garbage line at 3, sample 100 (lines 401-404) removed, a duplicate of
# line 1000 (line 998 of the damaged file), a wrong DLC, a DROPCOUNT note, a
# saturated Fz (32767 counts), an RTR
awk 'NR == 3 { print "this is not a frame" }
     NR >= 401 && NR <= 404 { next }
     NR == 1000 { print; print; next }
     NR == 2000 { print "(1700000000.499000) can0 100#0000"; }
     NR == 3000 { print "DROPCOUNT: dropped 2 CAN frames on '\''can0'\'' socket (total drops 2)"; }
     NR == 3001 && /100#/ { sub(/100#............/, "100#00000000FF7F"); }
     NR == 3500 { print "(1700000000.874000) can0 110#R"; }
     { print }' "$T/clean.log" >"$T/damaged.log"
"$L" replay --strict "$T/damaged.log" >"$T/damaged.out" 2>"$T/damaged.err"
rc=$?
check "damaged trial: --strict exits 1" test "$rc" -eq 1
check "damaged trial: the garbage line is reported at line 3" grep -q "damaged.log:3: malformed line" "$T/damaged.err"
check "damaged trial: the missing sample is a seq gap at sample 100" grep -q "seq gap seq 100 sample 100" "$T/damaged.err"
check "damaged trial: the duplicate is reported with its frame id and line" grep -q "damaged.log:998: duplicate frame: frame 0x111 seq 249 sample 249" "$T/damaged.err"
check "damaged trial: the wrong DLC is reported" grep -q "wrong DLC: frame 0x100: FP_FORCE has DLC 2, expected 8" "$T/damaged.err"
check "damaged trial: the DROPCOUNT note is counted as 2 lost frames" grep -q "kernel dropped frames: DROPCOUNT note, total 2 (2)" "$T/damaged.err"
check "damaged trial: the saturated Fz is flagged" grep -q "flags:    1 sample(s) with a saturated channel" "$T/damaged.out"
check "damaged trial: the RTR frame is reported" grep -q "remote request (RTR): frame 0x110" "$T/damaged.err"
check "damaged trial: the rest still decodes (9999 samples)" grep -q "samples:  9999 " "$T/damaged.out"

rm -rf "$T"
echo "vcan_replay_cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
