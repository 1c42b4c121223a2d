#!/bin/sh
# tests/target/tools/insn_per_call.sh CPU SCENARIO STEP FUNC [HELPER...] — exact
# Cortex-M instructions per call of FUNC within one scenario step.
#
# Runs the target under qemu with the insn_count plugin's profile=STEP (how
# often each instruction address executed in that step), then prints
#   calls   = executions of FUNC's first instruction
#   insns   = instructions executed inside FUNC and the listed HELPERs
#             (static functions FUNC calls that GCC did not inline; list
#             them, or their cost is missed — `nm -S` the ELF to see them)
#   per call = insns / calls.
# The helpers must not be called from elsewhere in the step, or their
# instructions are counted against FUNC. Example:
#   sh tests/target/tools/insn_per_call.sh m4 gm_back_somersault_m2 100 fx_div \
#       fx_div_impl fx_recip_3by2_i fx_recip_word_i fx_div_digit
BUILD=${BUILD:-build}
T=$BUILD/target
PREFIX=${TGT_PREFIX:-arm-none-eabi-}
QEMU=${QEMU:-qemu-system-arm}
PLUGIN=$T/plugin/libinsn_count.so
cpu=$1
scn=$2
k=$3
shift 3
if [ -z "$1" ]; then
    echo "usage: insn_per_call.sh CPU SCENARIO STEP FUNC [HELPER...]" >&2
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
prof=$OUT/percall-$cpu-$scn-$k.txt
timeout 300 "$QEMU" -M "$machine" -display none -monitor none -serial none \
    -chardev "file,id=sh,path=$OUT/percall-$cpu-$scn-$k.console" \
    -semihosting-config "enable=on,target=native,chardev=sh,arg=lm_target,arg=$scn" \
    -plugin "$PLUGIN,begin=0x$begin,end=0x$end,out=$prof,profile=$k" \
    -kernel "$elf" || exit 1
# address ranges of the functions (nm -S: address, size, type, name)
"${PREFIX}nm" -S --defined-only "$elf" >"$OUT/percall-$cpu.syms"
awk -v funcs="$*" '
function hex(s,   i, c, v) { v = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; v = v * 16 + c }
    return v }
BEGIN { n = split(funcs, fn, " "); for (i = 1; i <= n; i++) want[fn[i]] = i }
FILENAME ~ /syms$/ { if (NF == 4 && ($4 in want)) { lo[$4] = hex($1); hi[$4] = hex($1) + hex($2) } next }
/^#/ { next }
{ a = hex($1); c = $2 + 0
  for (f in lo) if (a >= lo[f] && a < hi[f]) { insns += c; per[f] += c; if (a == lo[f] && f == fn[1]) calls += c } }
END {
    for (i = 1; i <= n; i++) if (!(fn[i] in lo)) { printf "no symbol %s\n", fn[i]; bad = 1 }
    if (calls == 0) { printf "%s not called in this step\n", fn[1]; exit 1 }
    for (i = 1; i <= n; i++) printf "  %-24s %10d\n", fn[i], per[fn[i]]
    printf "%s: calls %d  insns %d  per call %.1f\n", fn[1], calls, insns, insns / calls
    exit bad
}' "$OUT/percall-$cpu.syms" "$prof.profile"
