#!/bin/sh
# tools/programs/bench_programs.sh — exact instruction counts of whole
# programs (make bench-programs; programs.mk says why).
#
#   LANDING=path   the binary to count (default $BUILD/landing); run from the
#                  tree whose data/ it should read (an older build reads its
#                  own tree's files), so the same command measures a before
#   PROGRAMS=list  which programs (default: reproduce); also: diagnose
#
# Each program runs with --threads 1 (one guest thread: the plugin's counter
# is not atomic). The plugin's markers are put at address 0x1, which never
# executes, so it records only its total (total_insns). Under qemu the
# programs run about 15-30 x slower than natively: reproduce --quick takes
# 2.5-8 minutes, the diagnosis row 6 minutes.
set -u
BUILD=${BUILD:-build}
PLUGIN=${PLUGIN:-$BUILD/target/plugin/libinsn_count.so}
LANDING=${LANDING:-$BUILD/landing}
PROGRAMS=${PROGRAMS:-reproduce}
T=$(mktemp -d "${TMPDIR:-/tmp}/bench-programs.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
case "$PLUGIN" in /*) ;; *) PLUGIN=$(pwd)/$PLUGIN ;; esac
for f in "$PLUGIN" "$LANDING"; do
    if [ ! -f "$f" ]; then
        echo "bench-programs: $f not found" >&2
        exit 1
    fi
done
echo "program,insn_total,qemu_wall_s"
rc=0
for p in $PROGRAMS; do
    case "$p" in
    reproduce) label="reproduce --quick --threads 1"; set -- reproduce --quick --threads 1 --out "$T/rep" ;;
    diagnose) label="diagnose --self-test --cases 1 --only strength:ankle --threads 1"
        set -- diagnose --self-test --cases 1 --only strength:ankle --threads 1 ;;
    *) echo "bench-programs: unknown program '$p' (reproduce, diagnose)" >&2; rc=1; continue ;;
    esac
    start=$(date +%s)
    if ! qemu-x86_64 -plugin "$PLUGIN,begin=0x1,end=0x1,out=$T/$p.cnt" "$LANDING" "$@" >"$T/$p.log" 2>&1; then
        echo "bench-programs: '$LANDING $*' failed under qemu; its last lines:" >&2
        tail -n 5 "$T/$p.log" >&2
        rc=1
        continue
    fi
    wall=$(( $(date +%s) - start ))
    n=$(sed -n 's/^# insn_count: .* total_insns=\([0-9]*\) .*/\1/p' "$T/$p.cnt")
    if [ -z "$n" ]; then
        echo "bench-programs: no total in $T/$p.cnt" >&2
        rc=1
        continue
    fi
    echo "$label,$n,$wall"
done
exit $rc
