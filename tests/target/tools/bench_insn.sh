#!/bin/sh
# tests/target/tools/bench_insn.sh — `make bench-insn`: exact instructions per
# scenario step.
#   target: qemu-system-arm with the TCG plugin tools/qemu-plugin/insn_count.c
#           counting guest instructions from lm_step_begin to lm_step_end
#           (tests/target/run.c) for every step; Cortex-M4F (mps2-an386) and
#           Cortex-M3 (mps2-an385). These are instruction counts, not cycles.
#   host:   valgrind --tool=callgrind --toggle-collect='lm_run_step*': total Ir
#           of all steps / steps, for the native __int128 build (gcc -O2) and
#           the portable 128-bit build (gcc -O2 -DFX_PORTABLE_128). (Per-step
#           host counts and their max/min for the landings: `landing bench`.)
# The gymnast landings (scenarios gm_*) are also summarised per actuator model
# over all four landings (tests/target/tools/insn_gm_table.sh).
# Per-step files are kept in build/target/bench/.
BUILD=${BUILD:-build}
T=$BUILD/target
PREFIX=${TGT_PREFIX:-arm-none-eabi-}
QEMU=${QEMU:-qemu-system-arm}
PLUGIN=$T/plugin/libinsn_count.so
OUT=$T/bench
mkdir -p "$OUT"
status=0

scenarios=$("$T/host/gcc-O2/host_run" --list) || exit 1

sym() { "${PREFIX}nm" "$1" | awk -v s="$2" '$3 == s { print $1 }'; }

echo "== Cortex-M instructions per step (qemu TCG plugin, exact) =="
for cpu in m4 m3; do
    case $cpu in
    m4) machine=mps2-an386 ;;
    m3) machine=mps2-an385 ;;
    esac
    elf=$T/$cpu/lm_target.elf
    begin=$(sym "$elf" lm_step_begin)
    end=$(sym "$elf" lm_step_end)
    if [ -z "$begin" ] || [ -z "$end" ]; then
        echo "bench: markers not found in $elf" >&2
        exit 1
    fi
    for s in $scenarios; do
        f=$OUT/$cpu-$s.txt
        rm -f "$f"
        timeout 300 "$QEMU" -M "$machine" -display none -monitor none -serial none \
            -chardev "file,id=sh,path=$OUT/$cpu-$s.console" \
            -semihosting-config "enable=on,target=native,chardev=sh,arg=lm_target,arg=$s" \
            -plugin "$PLUGIN,begin=0x$begin,end=0x$end,out=$f" -kernel "$elf"
        rc=$?
        if [ "$rc" -ne 0 ] || [ ! -s "$f" ]; then
            echo "bench: $cpu $s: qemu exit $rc" >&2
            status=1
            continue
        fi
        steps=$(sed -n 's/^scenario [^ ]* steps \([0-9]*\) .*/\1/p' "$OUT/$cpu-$s.console")
        records=$(grep -vc '^#' "$f")
        if [ "$records" != "$steps" ]; then
            echo "bench: $cpu $s: $records records for $steps steps" >&2
            status=1
        fi
        sh tests/target/tools/insn_report.sh "$cpu $s" "$f" || status=1
    done
done

echo "(max/min <= 1.10 is the deterministic-time claim for model scenarios; fx_ops is a"
echo " micro-benchmark of single operations on random operands, expected to exceed it)"
echo "== gymnast landings: instructions per gm_step over all steps of the four landings, per model =="
sh tests/target/tools/insn_gm_table.sh "$OUT" || status=1
echo "== host instructions per step (callgrind Ir, x86-64) =="
if ! command -v valgrind >/dev/null 2>&1; then
    echo "bench: valgrind not installed (tools/deps.sh installs it)" >&2
    exit 1
fi
for v in gcc-O2 gcc-O2-portable; do
    for s in $scenarios; do
        cg=$OUT/callgrind.$v.$s.out
        valgrind --tool=callgrind --callgrind-out-file="$cg" --toggle-collect='lm_run_step*' \
            "$T/host/$v/host_run" "$s" >"$OUT/callgrind.$v.$s.stdout" 2>"$OUT/callgrind.$v.$s.log"
        rc=$?
        steps=$(sed -n 's/^scenario [^ ]* steps \([0-9]*\) .*/\1/p' "$OUT/callgrind.$v.$s.stdout")
        ir=$(awk '/^(summary|totals):/ { print $2; exit }' "$cg" 2>/dev/null)
        if [ "$rc" -ne 0 ] || [ -z "$steps" ] || [ -z "$ir" ] || [ "$steps" -eq 0 ]; then
            echo "bench: callgrind $v $s failed (exit $rc); see $OUT/callgrind.$v.$s.log" >&2
            status=1
            continue
        fi
        awk -v l="host $v $s" -v ir="$ir" -v n="$steps" \
            'BEGIN { printf "%s: steps %d  total Ir %d  Ir/step %.1f\n", l, n, ir, ir / n }'
    done
done
exit $status
