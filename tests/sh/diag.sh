#!/bin/sh
# The missing-effect workflow from the command line (issue 7): landing synth
# writes SYNTHETIC recorded trials, landing diagnose names what is hidden in
# them, and the reduced hidden-effect self-test in the library's own forms
# (the regression check of issue 13) meets its acceptance criteria (>= 90 %
# of hidden single effects named, <= 10 % false alarms, gap left <= 50 %
# when named). The full matrix: make diag-selftest-full. The alternate-form
# matrix of the independent generator: tests/sh/diag_alt.sh.
. tests/sh/lib.inc

D=$T_TMP
# --- synth ---------------------------------------------------------------------
expect_status "synth with an unknown effect is a usage error" 2 "$LANDING" synth --out "$D/x.log" --effect no_such
expect_grep "  ... and says which" "$T_TMP/err" "unknown effect 'no_such'"
expect_status "synth with an effect that needs its place is a usage error" 2 "$LANDING" synth --out "$D/x.log" --effect joint_damping=5
expect_grep "  ... and lists the places" "$T_TMP/err" "effect 'joint_damping' needs a variant: write one of joint_damping:all, joint_damping:ankle, joint_damping:knee, joint_damping:hip"
expect_status "synth with a parameter out of bounds is a usage error" 2 "$LANDING" synth --out "$D/x.log" --effect shock_delay=99
expect_status "synth without --out is a usage error" 2 "$LANDING" synth
expect_status "synth writes a trial with a hidden ankle strength deficit" 0 \
    "$LANDING" synth --out "$D/back.log" --trial back-somersault --wobble no --effect strength:ankle=0.6 --seed 4
if [ -s "$D/back.log" ] && [ -s "$D/back.log.ini" ]; then pass "synth wrote LOG and LOG.ini"; else fail "synth wrote LOG and LOG.ini"; fi
expect_grep "the sidecar says SYNTHETIC" "$D/back.log.ini" '^note = SYNTHETIC DATA - NOT A MEASUREMENT'
expect_grep "the sidecar names the hidden effect" "$D/back.log.ini" '^effects = strength:ankle '
expect_grep "the sidecar gives its parameter" "$D/back.log.ini" '^t0_factor = 0.6 '
expect_grep "the sidecar gives the seed" "$D/back.log.ini" '^seed = 4 '
expect_grep "the sidecar has the touchdown state" "$D/back.log.ini" '^vertical_velocity_mps = 6.4'
bad=$(grep -vc ' synthetic ' "$D/back.log")
if [ "$bad" -eq 0 ]; then pass "every log line names the interface 'synthetic'"; else fail "log lines without 'synthetic'" "$bad lines"; fi
expect_status "the log replays through the HAL" 0 "$LANDING" replay "$D/back.log" --strict
expect_grep "  ... every sample complete" "$T_TMP/out" 'samples:  601 \(601 complete, 0 incomplete\)'
expect_grep "  ... the touchdown-state frames are on the bus" "$T_TMP/out" '3 touchdown-state'
for t in front-somersault handspring; do
    "$LANDING" synth --out "$D/$t.log" --trial $t --wobble no --effect strength:ankle=0.6 --seed 5 >/dev/null 2>&1
done
cat > "$D/base.ini" <<'INI'
[spec]
kind = landing ; test base: the data model with the wobbling masses locked
trial = back-somersault ; data trial
model = 3 ; actuator model
wobble = no ; wobbling masses locked
INI

# --- diagnose --------------------------------------------------------------------
expect_status "diagnose with no trial is a usage error" 2 "$LANDING" diagnose
expect_status "diagnose of a missing log fails" 1 "$LANDING" diagnose --trial "$D/none.log"
expect_status "diagnose names the hidden effect in three trials" 0 \
    "$LANDING" diagnose --trial "$D/back.log" --trial "$D/front-somersault.log" --trial "$D/handspring.log" \
    --base "$D/base.ini" --out "$D/res" --threads 2
cp "$T_TMP/out" "$D/report.md"
expect_grep "  ... the report says the trials are synthetic" "$D/report.md" 'SYNTHETIC'
expect_grep "  ... locates the disagreement by channel and phase" "$D/report.md" '^\| [a-z.-]+\.log \| (vertical force|horizontal force|moment about the MP) \| (impact|loading|unloading)'
expect_grep "  ... adds strength at the ankle" "$D/report.md" '^\*\*Added: strength error at one joint\*\* .*ankle plantar-flexor strength x0\.6'
expect_grep "  ... with a held-out check" "$D/report.md" 'held-out check passed'
expect_grep "  ... and stops there" "$D/report.md" '(^Nothing more is added|nothing more can pay)'
for f in extended.ini gaps.svg overlay-1-back.log.svg; do
    if [ -s "$D/res/$f" ]; then pass "diagnose wrote $f"; else fail "diagnose wrote $f"; fi
done
expect_grep "the SVG overlay is a titled SVG" "$D/res/overlay-1-back.log.svg" '<title>|SYNTHETIC back.log'
expect_grep "the extended spec has the effect" "$D/res/extended.ini" '^id = strength:ankle '
expect_status "diagnose against the extended spec" 0 \
    "$LANDING" diagnose --trial "$D/back.log" --trial "$D/front-somersault.log" --base "$D/res/extended.ini" --threads 2
expect_grep "  ... finds nothing missing beyond noise" "$T_TMP/out" '^Nothing is missing beyond noise'

# --- drop tests ------------------------------------------------------------------
for v in 4.30 6.50; do
    "$LANDING" synth --out "$D/drop-$v.log" --drop model.1 --v-down $v --effect mat_mass=3 --seed 9 >/dev/null 2>&1
done
expect_grep "a drop sidecar says it is a drop" "$D/drop-4.30.log.ini" '^kind = drop '
expect_status "diagnose of two drop tests on the single-spring mat" 0 \
    "$LANDING" diagnose --trial "$D/drop-4.30.log" --trial "$D/drop-6.50.log" --threads 2
expect_grep "  ... adds the mat's effective mass" "$T_TMP/out" '^\*\*Added: mat effective mass\*\* .*3\.0[0-9] kg'
# a mat layer the model's step cannot follow (a 10 g layer between two 1e9
# N/m springs: omega dt 4.47 at the drop's 10 us step, beyond semi-implicit
# Euler's 2; its mode grows x17.9 a step) is refused when the spec is read,
# naming the layer: its runs diverged, and gave gaps of 1.6e117 % that
# effects were named against
cat > "$D/diverges.ini" <<'INI'
[spec]
kind = drop ; test: an unstable mat
mat_model = model.3 ; data/mat/ch3-models.ini
[override]
mat.spring.0.stiffness_n_per_m = 1e9 ; test
mat.spring.1.stiffness_n_per_m = 1e9 ; test
mat.spring.0.damping = 0 ; test
mat.spring.1.damping = 0 ; test
mat.layer.0.mass_kg = 0.01 ; test
INI
expect_status "diagnose against a mat layer its step cannot follow fails" 1 \
    "$LANDING" diagnose --trial "$D/drop-4.30.log" --base "$D/diverges.ini" --rounds 1
expect_grep "  ... naming the layer and its omega dt" "$T_TMP/err" "diverges.ini: error: mat layer 0 \(0.01 kg on springs of 2e\+09 N/m and 0 N s/m of linear damping together\) grows x17.9 a step under the drop model's semi-implicit Euler \(omega dt 4.47, c dt / m 0\)"
if [ -s "$T_TMP/out" ]; then fail "  ... and prints no report" "$(head -c 200 "$T_TMP/out")"; else pass "  ... and prints no report"; fi
# a base model whose run diverges though its mat passes that check (the
# same light layer under heavy Hunt-Crossley damping, 1e7, which grows with
# the compression and is not in the check) is refused after its run, not
# compared
cat > "$D/damped.ini" <<'INI'
[spec]
kind = drop ; test: an unstable mat
mat_model = model.3 ; data/mat/ch3-models.ini
[override]
mat.spring.0.damping = 1e7 ; test
mat.spring.1.damping = 1e7 ; test
mat.layer.0.mass_kg = 0.01 ; test
INI
expect_status "diagnose against a base model that diverges fails" 1 \
    "$LANDING" diagnose --trial "$D/drop-4.30.log" --base "$D/damped.ini" --rounds 1
expect_grep "  ... naming the trial and what overflowed" "$T_TMP/err" "the base model's run for trial drop-4.30.log failed \(.*out of range.*flags 0x0[0-9a-f]\): the model saturates or diverges"
if [ -s "$T_TMP/out" ]; then fail "  ... and prints no report" "$(head -c 200 "$T_TMP/out")"; else pass "  ... and prints no report"; fi

# --- the reduced self-test matrix --------------------------------------------------
expect_status "diagnose --effect-sizes runs" 0 "$LANDING" diagnose --effect-sizes --threads 2
expect_status "diagnose --self-test (reduced matrix, one case per row) meets the acceptance criteria" 0 \
    nice "$LANDING" diagnose --self-test --cases 1 --threads 2
cp "$T_TMP/out" "$D/selftest.md"
# kept beside the test logs: the own-form matrix this run measured
mkdir -p "$BUILD/test-logs" && cp "$D/selftest.md" "$BUILD/test-logs/diag-matrix.md"
if [ "$(head -n 1 "$D/selftest.md")" = "hidden_effect,trials,named_correctly,named_other,nothing_named,median_gap_left_pct,undecided" ]; then
    pass "self-test header is exact"; else fail "self-test header" "got: $(head -n 1 "$D/selftest.md")"; fi
for row in none mat_mass mat_layer shock_delay horiz_nonlin wobble tendon strength:ankle strength:knee heel_pad \
    joint_damping:all joint_damping:knee bone emd plate_lowpass:zero_phase plate_lowpass:causal 'strength:ankle+shock_delay' drop:mat_mass \
    td_velocity:vertical plate_gain:all clock_offset:common plate_gain:vertical; do
    if grep -q "^$row,[0-9]" "$D/selftest.md"; then pass "self-test has row $row"; else fail "self-test has row $row"; fi
done
expect_grep "the thesis's ankle case is found and sized" "$D/selftest.md" '^thesis:ankle_strength_138_vs_255,1,1,0,0,'
expect_grep "the thesis's heel pad is judged negligible" "$D/selftest.md" '^thesis:heel_pad_negligible,1,1,0,1,'
expect_grep "the self-test prints its confusion matrix" "$D/selftest.md" '^\| hidden \\ named \|'
expect_grep "the self-test passes" "$D/selftest.md" '^- PASS'
grep -E '^(- hidden|- false|- correctly|Run time)' "$D/selftest.md" | sed 's/^/    /'
expect_status "self-test --format csv prints the table only" 0 nice "$LANDING" diagnose --self-test --format csv --only drop --threads 2
n=$(wc -l < "$T_TMP/out")
if [ "$n" -eq 7 ]; then pass "csv: header and 6 drop rows"; else fail "csv lines" "got $n"; fi
finish
