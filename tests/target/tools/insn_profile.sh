#!/bin/sh
# tests/target/tools/insn_profile.sh CPU SCENARIO STEP_A STEP_B — where does the
# cost of one step differ from another's? Runs the target under qemu with the
# insn_count plugin's profile=K twice and prints, per function, the
# instructions executed in step A, in step B, and B - A (functions with no
# difference left out unless VERBOSE=1). Use the min/max steps that
# `make bench-insn` reports, e.g.
#   sh tests/target/tools/insn_profile.sh m4 drop_m5_oblique 16483 5901
BUILD=${BUILD:-build}
T=$BUILD/target
PREFIX=${TGT_PREFIX:-arm-none-eabi-}
QEMU=${QEMU:-qemu-system-arm}
PLUGIN=$T/plugin/libinsn_count.so
cpu=$1
scn=$2
a=$3
b=$4
if [ -z "$b" ]; then
    echo "usage: insn_profile.sh CPU SCENARIO STEP_A STEP_B" >&2
    exit 2
fi
case $cpu in
m4) machine=mps2-an386 ;;
m3) machine=mps2-an385 ;;
*) echo "CPU is m4 or m3" >&2; exit 2 ;;
esac
elf=$T/$cpu/lm_target.elf
OUT=$T/bench
mkdir -p "$OUT"
sym() { "${PREFIX}nm" "$elf" | awk -v s="$1" '$3 == s { print $1 }'; }
begin=$(sym lm_step_begin)
end=$(sym lm_step_end)
for k in "$a" "$b"; do
    timeout 300 "$QEMU" -M "$machine" -display none -monitor none -serial none \
        -chardev "file,id=sh,path=$OUT/prof-$cpu-$scn-$k.console" \
        -semihosting-config "enable=on,target=native,chardev=sh,arg=lm_target,arg=$scn" \
        -plugin "$PLUGIN,begin=0x$begin,end=0x$end,out=$OUT/prof-$cpu-$scn-$k.txt,profile=$k" \
        -kernel "$elf" || exit 1
done
"${PREFIX}nm" -n --defined-only "$elf" | awk '$2 ~ /^[tTwW]$/ { print $1, $3 }' >"$OUT/prof-$cpu.syms"
awk -v a="$a" -v b="$b" -v verbose="${VERBOSE:-0}" '
function hex(s,   i, c, v) { v = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
    return v }
function fn(addr,   lo, hi, mid) { lo = 1; hi = ns; if (addr < sa[1]) return "?"
    while (lo < hi) { mid = int((lo + hi + 1) / 2); if (sa[mid] <= addr) lo = mid; else hi = mid - 1 }
    return sn[lo] }
FILENAME ~ /syms$/ { ns++; sa[ns] = hex($1); sn[ns] = $2; next }
/^#/ { next }
{ f = fn(hex($1)); if (FILENAME ~ ("-" a ".txt.profile$")) ca[f] += $2; else cb[f] += $2; seen[f] = 1 }
END {
    printf "%-34s %10s %10s %8s\n", "function", "step " a, "step " b, "diff"
    for (f in seen) { d = cb[f] - ca[f]; ta += ca[f]; tb += cb[f]
        if (d != 0 || verbose) printf "%-34s %10d %10d %+8d\n", f, ca[f], cb[f], d }
    printf "%-34s %10d %10d %+8d\n", "TOTAL", ta, tb, tb - ta
}' "$OUT/prof-$cpu.syms" "$OUT/prof-$cpu-$scn-$a.txt.profile" "$OUT/prof-$cpu-$scn-$b.txt.profile"
