#!/bin/sh
# tests/sh/recorded.sh — the stored SYNTHETIC recorded trials of data/trials/recorded/
#   - each regenerates byte-identical from its line in make.sh (model, sensor
#     model and bus encoding unchanged; a deliberate change regenerates them)
#   - each replays clean: 601 samples, no gap, duplicate or condition, and the
#     sidecar says SYNTHETIC
#   - diagnose on them: nothing missing for the base trial; the 7 ms shock
#     delay named and sized; the thesis's ankle case (base T0 138 N m, trial
#     made at 255) named as strength:ankle with t0_factor within 10 % of 255/138
. tests/sh/lib.inc
R=data/trials/recorded
D=$T_TMP
LANDING_ABS=$(cd "$(dirname "$LANDING")" && pwd)/$(basename "$LANDING")

if sh "$R/make.sh" "$LANDING_ABS" "$D/regen" >"$D/regen.out" 2>&1; then pass "make.sh regenerates the set"
else fail "make.sh regenerates the set" "$(head -c 600 "$D/regen.out")"; fi
n=0
for f in "$R"/*.log; do
    b=$(basename "$f")
    n=$((n + 1))
    if cmp -s "$f" "$D/regen/$b" && cmp -s "$f.ini" "$D/regen/$b.ini"; then pass "$b: regenerates byte-identical (log and sidecar)"
    else fail "$b: regenerated copy differs from the stored one" "rerun: sh $R/make.sh \$PWD/build/landing $R"; fi
    expect_grep "$b: sidecar says SYNTHETIC" "$f.ini" "^note = SYNTHETIC DATA - NOT A MEASUREMENT"
    expect_status "$b: replay" 0 "$LANDING" replay "$f"
    expect_grep "$b: replay: 601 complete samples, no gap or duplicate" "$T_TMP/out" \
        "^samples: +601 \(601 complete, 0 incomplete\); 0 missing in 0 gap\(s\); 0 duplicate, 0 late, 0 out-of-order"
    expect_grep "$b: replay: no condition" "$T_TMP/out" "^conditions: 0$"
done
if [ "$n" -ge 5 ]; then pass "$n stored trials"; else fail "stored trials: only $n"; fi

expect_status "diagnose back-somersault (nothing hidden)" 0 "$LANDING" diagnose --trial "$R/back-somersault.log" --threads 2
expect_grep "diagnose back-somersault: nothing missing" "$T_TMP/out" "^Nothing is missing beyond noise"

# one landing with its plate 7 ms late: a wave through the mat or a clock offset between the
# kinematics and the plate look the same in the plate forces, and one trial's EMG (the only
# other clock) cannot time it to better than ~2 ms: undecided, both sized
expect_status "diagnose back-somersault-delay7ms" 0 "$LANDING" diagnose --trial "$R/back-somersault-delay7ms.log" --threads 2
expect_grep "diagnose delay7ms: shock delay or clock offset, undecided" "$T_TMP/out" \
    "^\*\*Undecided: (shock_delay or clock_offset:common|clock_offset:common or shock_delay): these trials cannot tell them apart"
d_ms=$(sed -n 's/^| shock_delay | delay_ms = \([0-9.]*\) | .*/\1/p' "$T_TMP/out" | head -n 1)
if [ -n "$d_ms" ] && awk -v d="$d_ms" 'BEGIN { exit !(d >= 6.3 && d <= 7.7) }'; then pass "diagnose delay7ms: the delay sized $d_ms ms (7 +- 10 %)"
else fail "diagnose delay7ms: size" "got '$d_ms' ms"; fi

expect_status "diagnose handspring, base ankle T0 138 N m" 0 "$LANDING" diagnose --trial "$R/handspring.log" \
    --base "$R/handspring-ankle-138nm.spec.ini" --threads 2
expect_grep "diagnose ankle: strength:ankle named" "$T_TMP/out" "^- \*\*strength error at one joint\*\*: ankle"
f=$(sed -n 's/^- \*\*strength error at one joint\*\*: ankle plantar-flexor strength x\([0-9.]*\).*/\1/p' "$T_TMP/out")
if [ -n "$f" ] && awk -v f="$f" 'BEGIN { w = 255 / 138; exit !(f / w >= 0.9 && f / w <= 1.1) }'; then
    pass "diagnose ankle: t0_factor $f (255/138 = 1.848 within 10 %)"
else fail "diagnose ankle: t0_factor" "got '$f'"; fi
finish
