#!/bin/sh
# tests/target/tools/bench_insn_csv.sh — `make bench-insn-csv`: the per-step cost of
# the gymnast landings on the microcontrollers, as CSV on stdout:
#   cpu,model,insn_per_step_mean,insn_step_max_over_min
# one row per CPU (cortex-m4: qemu mps2-an386, cortex-m3: mps2-an385) and
# actuator model (1, 2, 3), over every step of the four landings
# (scenarios gm_<trial>_m<model>, each its trial's default duration). The
# counts are exact guest instructions from lm_step_begin to lm_step_end
# (tests/target/run.c) recorded per step by the TCG plugin
# tools/qemu-plugin/insn_count.c: instructions, not cycles (qemu has no
# timing model). Per-step files are kept in build/target/bench-csv/.
# Progress and errors go to stderr; exit status 1 if any run failed.
BUILD=${BUILD:-build}
T=$BUILD/target
PREFIX=${TGT_PREFIX:-arm-none-eabi-}
QEMU=${QEMU:-qemu-system-arm}
PLUGIN=$T/plugin/libinsn_count.so
OUT=$T/bench-csv
mkdir -p "$OUT"
status=0

sym() { "${PREFIX}nm" "$1" | awk -v s="$2" '$3 == s { print $1 }'; }

scenarios=$("$T/host/gcc-O2/host_run" --list | grep '^gm_') || exit 1
echo "cpu,model,insn_per_step_mean,insn_step_max_over_min"
for cpu in m4 m3; do
    case $cpu in
    m4) machine=mps2-an386; name=cortex-m4 ;;
    m3) machine=mps2-an385; name=cortex-m3 ;;
    esac
    elf=$T/$cpu/lm_target.elf
    begin=$(sym "$elf" lm_step_begin)
    end=$(sym "$elf" lm_step_end)
    if [ -z "$begin" ] || [ -z "$end" ]; then
        echo "bench-insn-csv: markers not found in $elf" >&2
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
        steps=$(sed -n 's/^scenario [^ ]* steps \([0-9]*\) .*/\1/p' "$OUT/$cpu-$s.console")
        records=$(grep -vc '^#' "$f" 2>/dev/null)
        if [ "$rc" -ne 0 ] || [ -z "$steps" ] || [ "$records" != "$steps" ]; then
            echo "bench-insn-csv: $cpu $s: qemu exit $rc, $records records for '$steps' steps" >&2
            status=1
        fi
    done
    for m in 1 2 3; do
        files=$(ls "$OUT/$cpu"-gm_*_m"$m".txt 2>/dev/null)
        if [ -z "$files" ]; then
            echo "bench-insn-csv: no records for $cpu model $m" >&2
            status=1
            continue
        fi
        # shellcheck disable=SC2086 # one argument per file is intended
        awk -v cpu="$name" -v m="$m" '
        /^#/ || NF == 0 { next }
        { v = $1 + 0; if (n == 0 || v < min) min = v; if (n == 0 || v > max) max = v; sum += v; n++ }
        END { if (n == 0 || min == 0) exit 1; printf "%s,%d,%.1f,%.4f\n", cpu, m, sum / n, max / min }' $files || status=1
    done
done
exit $status
