#!/bin/sh
# tests/sh/target.sh — the embedded-target and determinism tests (run by
# tests/run.sh from `make test`, or alone by `make target-test`). Needs the
# artifacts of `make target-build`. Every value compared here is computed in
# this run: nothing is pinned.
#
#   1. the field tables describe every value of each scenario's structs
#   2. the host runner gives the same result lines in every variant
#      (gcc -O0/-O2/-O3, -DFX_PORTABLE_128, clang, ASan+UBSan)
#   3. the Cortex-M4F ELF under qemu mps2-an386 and the Cortex-M3 soft-float
#      ELF under mps2-an385 print exactly the host's lines and exit 0
#   3b. the twelve gymnast landings (4 trials x models 1-3): the final state
#      hash each target prints equals the "State hash" `landing simulate`
#      computes for the same landing with the product's host build
#   3c. fx_exact: on host, M4 and M3, fx_div / fx_sqrt equal the bit-serial
#      references fx_div_ref / fx_sqrt_ref on 64000 random operand pairs
#   4. footprint (.text .rodata .data .bss .stack) and the RAM budget
#   5. no floating-point instruction, no soft-float helper, no heap, no
#      undefined symbol in the ELFs — and the scans and linker assertions
#      do fire on objects that break the rules
#
# Prints "ok"/"FAIL" per case and "target: N passed, N failed" last.

BUILD=${BUILD:-build}
T=$BUILD/target
PREFIX=${TGT_PREFIX:-arm-none-eabi-}
QEMU=${QEMU:-qemu-system-arm}
QEMU_TIMEOUT=${QEMU_TIMEOUT:-60}
TMP=$T/test-tmp
VARIANTS="gcc-O0 gcc-O2 gcc-O3 gcc-O2-portable clang-O2 clang-O3 clang-O3-portable gcc-O1-ubsan"
REF_VARIANT=gcc-O2
CPUS="m4 m3"

pass=0
fail=0
t_start=$(date +%s%N)

ok() {
    echo "ok   $1"
    pass=$((pass + 1))
}
bad() {
    echo "FAIL $1"
    shift
    for l in "$@"; do
        echo "  $l"
    done
    fail=$((fail + 1))
}
finish() {
    t_end=$(date +%s%N)
    echo "target tests took $(((t_end - t_start) / 1000000)) ms"
    echo "target: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit $?
}
indent() {
    sed 's/^/    /'
}
ms_since() {
    echo $((($(date +%s%N) - $1) / 1000000))
}

machine_of() {
    case "$1" in
    m4) echo mps2-an386 ;;
    m3) echo mps2-an385 ;;
    esac
}

# run_qemu CPU OUTFILE [SCENARIO] — exit status of the target program
run_qemu() {
    elf=$T/$1/lm_target.elf
    out=$2
    args="arg=lm_target"
    [ -n "$3" ] && args="$args,arg=$3"
    rm -f "$out"
    timeout "$QEMU_TIMEOUT" "$QEMU" -M "$(machine_of "$1")" -display none -monitor none -serial none \
        -chardev "file,id=sh,path=$out" -semihosting-config "enable=on,target=native,chardev=sh,$args" \
        -kernel "$elf" >"$out.stderr" 2>&1
}

mkdir -p "$TMP"

# ---- 0. artifacts -----------------------------------------------------------
missing=""
for c in $CPUS; do
    [ -f "$T/$c/lm_target.elf" ] || missing="$missing $T/$c/lm_target.elf"
done
for v in $VARIANTS; do
    [ -x "$T/host/$v/host_run" ] || missing="$missing $T/host/$v/host_run"
done
for tool in "${PREFIX}gcc" "${PREFIX}objdump" "${PREFIX}nm" "${PREFIX}size" "$QEMU" timeout; do
    command -v "$tool" >/dev/null 2>&1 || missing="$missing $tool"
done
if [ -n "$missing" ]; then
    bad "artifacts and tools present (run 'make target-build'; tools/deps.sh installs the tools)" "missing:$missing"
    finish
fi
ok "artifacts and tools present"

# ---- 1. layout --------------------------------------------------------------
if "$T/host/$REF_VARIANT/host_run" --check-layout >"$TMP/layout.txt" 2>&1; then
    ok "field tables describe every value of each scenario's state and model"
    indent <"$TMP/layout.txt"
else
    bad "field tables describe every value of each scenario's state and model" "$(cat "$TMP/layout.txt")"
fi

# ---- 2. host variants -------------------------------------------------------
"$T/host/$REF_VARIANT/host_run" >"$TMP/host-ref.txt" 2>"$TMP/host-ref.err"
rc=$?
n_scn=$(grep -c '^scenario ' "$TMP/host-ref.txt")
if [ "$rc" -eq 0 ] && [ "$n_scn" -ge 1 ] && ! grep -q ' steps 0 ' "$TMP/host-ref.txt"; then
    ok "host reference ($REF_VARIANT): $n_scn scenario(s)"
    indent <"$TMP/host-ref.txt"
else
    bad "host reference ($REF_VARIANT) runs (exit $rc, $n_scn scenarios)" "$(cat "$TMP/host-ref.txt" "$TMP/host-ref.err")"
    finish
fi
n_distinct=$(sed 's/.* hash \(0x[0-9a-f]*\) .*/\1/' "$TMP/host-ref.txt" | sort -u | wc -l)
if [ "$n_distinct" -eq "$n_scn" ]; then
    ok "every scenario has its own hash ($n_distinct distinct)"
else
    bad "every scenario has its own hash" "only $n_distinct distinct hashes for $n_scn scenarios"
fi
for v in $VARIANTS; do
    [ "$v" = "$REF_VARIANT" ] && continue
    "$T/host/$v/host_run" >"$TMP/host-$v.txt" 2>"$TMP/host-$v.err"
    rc=$?
    if [ "$rc" -eq 0 ] && cmp -s "$TMP/host-ref.txt" "$TMP/host-$v.txt"; then
        ok "host $v == host $REF_VARIANT ($(sed 's/^\([^ ]*\) .* -I[^ ]*gen\/target /\1 /' "$T/host/$v/cflags"))"
    else
        bad "host $v == host $REF_VARIANT (exit $rc)" "$(diff "$TMP/host-ref.txt" "$TMP/host-$v.txt")" \
            "$(head -n 5 "$TMP/host-$v.err")"
    fi
done

# ---- 3. target runs under qemu ----------------------------------------------
for c in $CPUS; do
    t0=$(date +%s%N)
    run_qemu "$c" "$TMP/qemu-$c.txt"
    rc=$?
    dt=$(ms_since "$t0")
    grep '^scenario ' "$TMP/qemu-$c.txt" >"$TMP/qemu-$c.scn" 2>/dev/null
    if [ "$rc" -eq 0 ] && cmp -s "$TMP/host-ref.txt" "$TMP/qemu-$c.scn"; then
        ok "target $c ($(machine_of "$c")) hashes == host hashes (qemu exit 0, $dt ms)"
        indent <"$TMP/qemu-$c.txt"
    else
        bad "target $c ($(machine_of "$c")) hashes == host hashes (qemu exit $rc, $dt ms)" \
            "target said:" "$(cat "$TMP/qemu-$c.txt" "$TMP/qemu-$c.txt.stderr" 2>/dev/null)" \
            "host said:" "$(cat "$TMP/host-ref.txt")"
    fi
    used=$(sed -n 's/^stack_used \([0-9]*\) of \([0-9]*\) bytes$/\1/p' "$TMP/qemu-$c.txt")
    size=$(sed -n 's/^stack_used \([0-9]*\) of \([0-9]*\) bytes$/\2/p' "$TMP/qemu-$c.txt")
    if [ -n "$used" ] && [ -n "$size" ] && [ "$used" -gt 0 ] && [ $((used * 2)) -le "$size" ]; then
        ok "target $c stack high-water mark $used of $size bytes (at most half used)"
    else
        bad "target $c stack high-water mark at most half the stack" "stack_used='$used' of '$size'"
    fi
done
run_qemu m4 "$TMP/qemu-bad.txt" no_such_scenario
rc=$?
if [ "$rc" -eq 1 ] && grep -q 'unknown scenario' "$TMP/qemu-bad.txt"; then
    ok "target reports an unknown scenario name with exit status 1 (semihosting command line)"
else
    bad "target reports an unknown scenario name with exit status 1" "exit $rc: $(cat "$TMP/qemu-bad.txt")"
fi
head -n 1 "$TMP/host-ref.txt" >"$TMP/host-first.txt"
first=$(sed -n '1s/^scenario \([^ ]*\) .*/\1/p' "$TMP/host-ref.txt")
run_qemu m4 "$TMP/qemu-one.txt" "$first"
rc=$?
grep '^scenario ' "$TMP/qemu-one.txt" >"$TMP/qemu-one.scn" 2>/dev/null
if [ "$rc" -eq 0 ] && cmp -s "$TMP/host-first.txt" "$TMP/qemu-one.scn"; then
    ok "target runs just the scenario named on its command line ($first)"
else
    bad "target runs just the scenario named on its command line ($first)" "exit $rc: $(cat "$TMP/qemu-one.txt")"
fi

# ---- 3b. gymnast landings: target final hash == the harness's ---------------
# scenario gm_<trial with _ for ->_m<model>; the harness is build/landing
LANDING=${LANDING:-$BUILD/landing}
grep '^scenario gm_' "$TMP/host-ref.txt" >"$TMP/gm-ref.txt"
n_gm=$(wc -l <"$TMP/gm-ref.txt")
n_gm_want=0
for tr in back_somersault front_somersault handspring tsukahara; do
    for m in 1 2 3; do
        grep -q "^scenario gm_${tr}_m$m steps [1-9][0-9]* .* final 0x[0-9a-f]\{16\}\$" "$TMP/gm-ref.txt" &&
            n_gm_want=$((n_gm_want + 1))
    done
done
if [ "$n_gm" -eq 12 ] && [ "$n_gm_want" -eq 12 ]; then
    ok "all twelve landings (4 trials x models 1-3) are target scenarios with a final hash"
else
    bad "all twelve landings (4 trials x models 1-3) are target scenarios with a final hash" \
        "$n_gm gm scenario lines, $n_gm_want of the expected names:" "$(cat "$TMP/gm-ref.txt")"
fi
if [ ! -x "$LANDING" ]; then
    bad "harness $LANDING present (make all)"
else
    while read -r _ name _ steps _ _ _ _ _ _ _ final; do
        tr=$(echo "$name" | sed 's/^gm_\(.*\)_m[0-9]$/\1/' | tr _ -)
        m=$(echo "$name" | sed 's/^.*_m\([0-9]\)$/\1/')
        "$LANDING" simulate --trial "$tr" --model "$m" >"$TMP/sim-$name.txt" 2>&1
        rc=$?
        h_sim=$(sed -n 's/.*State hash \([0-9a-f]\{16\}\)\..*/0x\1/p' "$TMP/sim-$name.txt")
        n_sim=$(sed -n 's/.* \([0-9][0-9]*\) steps\..*/\1/p' "$TMP/sim-$name.txt")
        f_m4=$(sed -n "s/^scenario $name .* final \(0x[0-9a-f]*\)\$/\1/p" "$TMP/qemu-m4.scn")
        f_m3=$(sed -n "s/^scenario $name .* final \(0x[0-9a-f]*\)\$/\1/p" "$TMP/qemu-m3.scn")
        if [ "$rc" -eq 0 ] && [ -n "$h_sim" ] && [ "$h_sim" = "$final" ] && [ "$f_m4" = "$h_sim" ] &&
            [ "$f_m3" = "$h_sim" ] && [ "$n_sim" = "$steps" ]; then
            ok "landing $tr model $m: M4 and M3 final state hash $f_m4 == landing simulate's ($steps steps)"
        else
            bad "landing $tr model $m: target final state hash == landing simulate's" \
                "landing simulate (exit $rc): hash '$h_sim', $n_sim steps" \
                "host_run: $final, $steps steps; M4: '$f_m4'; M3: '$f_m3'"
        fi
    done <"$TMP/gm-ref.txt"
fi

# ---- 3c. fx_div / fx_sqrt == their bit-serial references on each CPU ---------
# scenario fx_exact (tests/target/scn_fx_exact.c) prints its mismatch count against
# fx_div_ref / fx_sqrt_ref as "final"; its hash (the fast results) is already
# compared host vs target above
for src in host-ref.txt qemu-m4.scn qemu-m3.scn; do
    line=$(grep '^scenario fx_exact ' "$TMP/$src")
    steps=$(echo "$line" | sed -n 's/^scenario fx_exact steps \([0-9]*\) .*/\1/p')
    final=$(echo "$line" | sed -n 's/.* final \(0x[0-9a-f]*\)$/\1/p')
    if [ -n "$steps" ] && [ "$steps" -gt 0 ] && [ "$final" = "0x0000000000000000" ]; then
        ok "fx_exact ($src): fx_div, fx_div_portable, fx_sqrt == the references on $((steps * 64)) operand pairs"
    else
        bad "fx_exact ($src): fx_div, fx_div_portable, fx_sqrt == the references" \
            "line: '$line' (final = (div mismatches << 32) | sqrt mismatches)"
    fi
done

# ---- 4. footprint and budget ------------------------------------------------
for c in $CPUS; do
    elf=$T/$c/lm_target.elf
    sizes=$("${PREFIX}size" -A "$elf")
    sec() { echo "$sizes" | awk -v s="$1" '$1 == s { print $2; f = 1 } END { if (!f) print 0 }'; }
    text=$(sec .text)
    rodata=$(sec .rodata)
    vectors=$(sec .vectors)
    exidx=$(sec .ARM.exidx)
    data=$(sec .data)
    bss=$(sec .bss)
    stack=$(sec .stack)
    sym() { "${PREFIX}nm" "$elf" | awk -v s="$1" '$3 == s { print $1 }'; }
    budget=$((0x$(sym LM_RAM_BUDGET)))
    code_budget=$((0x$(sym LM_CODE_BUDGET)))
    ram=$((0x$(sym _estack) - 0x$(sym _sdata)))
    code=$((vectors + text + rodata + exidx + data))
    line="$c: .vectors $vectors .text $text .rodata $rodata .ARM.exidx $exidx .data $data .bss $bss .stack $stack"
    if [ "$ram" -eq $((data + bss + stack)) ] && [ "$ram" -le "$budget" ] && [ "$code" -le "$code_budget" ]; then
        ok "footprint $c: RAM $ram of $budget bytes (.data+.bss+.stack), code $code of $code_budget bytes"
        echo "    $line"
    else
        bad "footprint $c within budget" "$line" "RAM $ram (budget $budget), code $code (budget $code_budget)"
    fi
done

# ---- 5. what must not be in the ELF -----------------------------------------
# VFP/NEON instructions all have UAL mnemonics starting with "v"; coprocessor
# access to CP10/CP11 (the FPU) by generic mcr/mrc/ldc/stc names p10/p11.
fp_insns() { # fp_insns FILE -> the offending disassembly lines
    "${PREFIX}objdump" -d "$1" | awk -F'\t' 'NF >= 3 && ($3 ~ /^v[a-z]/ || $4 ~ /(^|[ ,])p1[01],/)'
}
n_insns() {
    "${PREFIX}objdump" -d "$1" | awk -F'\t' 'NF >= 3 && $3 ~ /^[a-z]/' | wc -l
}
# soft-float helpers: __aeabi_{d,f}*, int<->float conversions, libgcc *sf/*df
SOFTFP_RE='^(__aeabi_([df][a-z0-9]+|[iu]?l?2[df]|ul2[df])|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord|fix|fixuns|float|floatun|extend|trunc|pow|powi)[a-z]*[sdtx]f[0-9]?)$'
softfp_syms() { # softfp_syms FILE -> defined or undefined helper symbols
    "${PREFIX}nm" "$1" | awk '{ print $NF }' | grep -E "$SOFTFP_RE"
}
HEAP_RE='^(malloc|free|calloc|realloc|_sbrk|sbrk|_malloc_r|_free_r|_calloc_r|_realloc_r|__libc_malloc|memalign|aligned_alloc|posix_memalign)$'

for c in $CPUS; do
    elf=$T/$c/lm_target.elf
    found=$(fp_insns "$elf")
    if [ -z "$found" ]; then
        ok "no floating-point instruction in the $c ELF ($(n_insns "$elf") instructions scanned)"
    else
        bad "no floating-point instruction in the $c ELF" "$(echo "$found" | head -n 10)"
    fi
    found=$(softfp_syms "$elf")
    if [ -z "$found" ]; then
        ok "no soft-float helper in the $c ELF"
    else
        bad "no soft-float helper in the $c ELF" "$found"
    fi
    found=$("${PREFIX}nm" "$elf" | awk '{ print $NF }' | grep -E "$HEAP_RE")
    undef=$("${PREFIX}nm" -u "$elf")
    if [ -z "$found" ] && [ -z "$undef" ]; then
        ok "no heap function and no undefined symbol in the $c ELF"
    else
        bad "no heap function and no undefined symbol in the $c ELF" "$found" "$undef"
    fi
done

# the scans must see what they look for
found=$(fp_insns "$T/m4/neg_float.o")
if [ -n "$found" ]; then
    ok "FP-instruction scan flags float code built for Cortex-M4F ($(echo "$found" | wc -l) instructions in neg_float.o)"
else
    bad "FP-instruction scan flags float code built for Cortex-M4F" "nothing found in $T/m4/neg_float.o"
fi
found=$(softfp_syms "$T/m3/neg_float.o")
if [ -n "$found" ]; then
    ok "soft-float scan flags float code built for Cortex-M3 ($(echo "$found" | tr '\n' ' '))"
else
    bad "soft-float scan flags float code built for Cortex-M3" "nothing found in $T/m3/neg_float.o"
fi
m4_cflags=$(sed 's/^[^ ]*gcc //; s/ -nostdlib.*//' "$T/m4/cflags")
# shellcheck disable=SC2086 # word splitting of the flags is intended
if grep -q -- '-mgeneral-regs-only' "$T/m4/cflags" &&
    ! "${PREFIX}gcc" $m4_cflags -c tests/target/tools/neg_float.c \
        -o "$TMP/neg_float_nofp.o" >"$TMP/neg_float_nofp.log" 2>&1; then
    ok "the M4 target flags make floating-point code a compile error (-mgeneral-regs-only)"
else
    bad "the M4 target flags make floating-point code a compile error" "$(head -n 5 "$TMP/neg_float_nofp.log" 2>/dev/null)"
fi

# the linker script's assertions must fire
link_m4=$(cat "$T/m4/link.cmd")
# shellcheck disable=SC2086
$link_m4 "$T/m4/neg_heap.o" -o "$TMP/neg_heap.elf" >"$TMP/neg_heap.log" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q 'heap linked in' "$TMP/neg_heap.log"; then
    ok "linking a malloc into the target fails on the linker script's heap assertion"
else
    bad "linking a malloc into the target fails on the heap assertion" "link exit $rc" "$(cat "$TMP/neg_heap.log")"
fi
# shellcheck disable=SC2086
$link_m4 -Wl,--defsym=LM_RAM_BUDGET=1024 -o "$TMP/neg_budget.elf" >"$TMP/neg_budget.log" 2>&1
rc=$?
if [ "$rc" -ne 0 ] && grep -q 'RAM budget exceeded' "$TMP/neg_budget.log"; then
    ok "a 1 KiB RAM budget makes the link fail on the budget assertion"
else
    bad "a 1 KiB RAM budget makes the link fail on the budget assertion" "link exit $rc" "$(cat "$TMP/neg_budget.log")"
fi

finish
