#!/bin/sh
# The independent generator of the hidden-effect self-test (issue 13,
# host/diagnose/alt.h): it shares no code with the effect library it tests
# (checked on the object files, with a planted violation that must be
# caught), `landing synth --alt` writes what it says, and the reduced
# alternate-form matrix (`diagnose --self-test --independent --cases 1`)
# runs with the acceptance printed.
. tests/sh/lib.inc

D=$T_TMP
OBJ=$BUILD/obj/1/host/diagnose

# --- independence: no alt_*.o calls into the library -----------------------
# the library's symbols: every effect's, input's and knob's definition and
# the helpers of effects.c (effect_*)
lib_refs() { nm -u "$@" 2>/dev/null | grep -E ' U (effect_|input_|knob_)' ; }
if ls "$OBJ"/alt_*.o >/dev/null 2>&1; then
    refs=$(lib_refs "$OBJ"/alt_*.o)
    if [ -z "$refs" ]; then pass "the generator's objects reference nothing of the effect library"; else
        fail "the generator's objects reference the effect library" "$refs"; fi
else
    fail "the generator's objects are built" "no $OBJ/alt_*.o"
fi
# planted: a copy of a generator file that calls the library's low-pass must be caught
cp host/diagnose/alt_plate.c "$D/planted.c"
cat >> "$D/planted.c" <<'EOF'
void planted_lowpass(sim_record *r);
void planted_lowpass(sim_record *r) { effect_lowpass_record(r, 20.0); }
EOF
if ${CC:-cc} -std=c99 -I. -Ihost/diagnose -c "$D/planted.c" -o "$D/planted.o" 2>"$D/cc.err"; then
    if [ -n "$(lib_refs "$D/planted.o")" ]; then pass "  ... a planted call into the library is caught"; else
        fail "  ... a planted call into the library is caught" "the check found nothing in planted.o"; fi
else
    fail "  ... the planted copy compiles" "$(head -c 400 "$D/cc.err")"
fi

# --- landing synth --alt ----------------------------------------------------
expect_status "synth --list-alt lists the forms" 0 "$LANDING" synth --list-alt --out "$D/x.log"
n=$(grep -c '^| [a-z_:]*@[a-z0-9_]* |' "$T_TMP/out")
if [ "$n" -ge 30 ]; then pass "  ... every form ($n)"; else fail "  ... every form" "got $n lines"; fi
expect_status "synth --alt with an unknown form is a usage error" 2 "$LANDING" synth --out "$D/x.log" --alt no_such@form
expect_status "synth --alt with too many parameters is a usage error" 2 \
    "$LANDING" synth --out "$D/x.log" --alt plate_lowpass@butter4_causal=30,2
expect_status "synth --alt with a parameter that is not a number is a usage error" 2 \
    "$LANDING" synth --out "$D/x.log" --alt plate_lowpass@butter4_causal=thirty
expect_status "synth --alt together with --effect is a usage error" 2 \
    "$LANDING" synth --out "$D/x.log" --alt plate_lowpass@butter4_causal=30 --effect mat_mass=2
expect_status "synth --alt writes a trial with a causal 4th-order 30 Hz plate filter" 0 \
    "$LANDING" synth --out "$D/lp.log" --trial handspring --wobble no --alt plate_lowpass@butter4_causal=30 --seed 3
expect_grep "  ... the sidecar names the form as what is hidden" "$D/lp.log.ini" '^effects = plate_lowpass@butter4_causal '
expect_grep "  ... and how it differs, with its parameter" "$D/lp.log.ini" '^hidden = plate_lowpass@butter4_causal: .*cutoff_hz = 30'
expect_status "  ... the log replays through the HAL" 0 "$LANDING" replay "$D/lp.log" --strict
expect_status "synth --alt misstates an input: the sidecar's velocity is not the truth" 0 \
    "$LANDING" synth --out "$D/v.log" --trial handspring --wobble no --alt td_velocity:vertical@per_trial=0.5 --seed 3
v=$(sed -n 's/^vertical_velocity_mps = \([0-9.]*\) .*/\1/p' "$D/v.log.ini")
if awk -v v="$v" 'BEGIN { exit !(v > 6.2 + 0.25 && v < 6.2 + 0.75) }'; then pass "  ... stated $v m/s for the true 6.2"; else
    fail "  ... stated velocity" "got '$v', wanted 6.2 + 0.3..0.7"; fi
expect_status "synth --alt clock offset: the stated touchdown moves, the plate does not" 0 \
    "$LANDING" synth --out "$D/c.log" --trial handspring --wobble no --alt clock_offset@drift=8 --seed 3
t_c=$(sed -n 's/^touchdown_t_us = \([0-9]*\) .*/\1/p' "$D/c.log.ini")
t_p=$(sed -n 's/^touchdown_t_us = \([0-9]*\) .*/\1/p' "$D/v.log.ini")
if [ $((t_c - t_p)) -eq 4000 ]; then pass "  ... by 4000 us (trial 0 of a drifting clock: half the offset)"; else
    fail "  ... stated touchdown moved" "by $((t_c - t_p)) us"; fi

# --- a plate zeroed under a load lifted before the drop -------------------------
# The quiet window before touchdown holds the step of the load lifted off (120 ms before
# impact): the plate's noise from it is the robust one (trial_data.c robust_sd), not the
# step's deviation (which made the floor 56 % and nothing named), and plate_offset, which
# fits where that load sat, is added.
expect_status "synth --alt: a drop on a plate zeroed under 150 N" 0 \
    "$LANDING" synth --out "$D/bz.log" --drop model.1 --v-down 5.25 --alt plate_offset@bad_zero=150 --seed 3
expect_status "  ... diagnose runs on it" 0 "$LANDING" diagnose --trial "$D/bz.log" --threads 1
# (its progress lines, on stderr)
floor=$(sed -n 's/^diagnose: base gap [0-9.]* %, noise floor \([0-9.]*\) %$/\1/p' "$T_TMP/err")
if [ -n "$floor" ] && awk -v f="$floor" 'BEGIN { exit !(f < 5.0) }'; then
    pass "  ... the noise floor ignores the step in the quiet window ($floor %)"; else
    fail "  ... the noise floor ignores the step" "got '$floor' %"; fi
expect_grep "  ... and the bad zero is named" "$T_TMP/err" '^diagnose: added plate_offset,'

# --- --progress: a line a finished case, every row's first case first ---------
nice "$LANDING" diagnose --self-test --independent --only drop:plate_gain --cases 2 --progress --threads 1 \
    >"$D/pg.md" 2>"$D/pg.err"
n=$(grep -c '^case [0-9]*/6: ' "$D/pg.err")
if [ "$n" -eq 6 ]; then pass "--progress: one line a case (6)"; else fail "--progress: one line a case" "got $n"; fi
# the cases are seeded by row and index, so the order only decides what a stopped run leaves;
# on one thread it is every row's case 0, then every row's case 1
order=$(sed -n 's/^case [0-9]*\/6: drop:plate_gain@\([a-z_]*\) #\([0-9]\):.*/\1\2/p' "$D/pg.err" | tr '\n' ' ')
if [ "$order" = "one_load_cell0 load_dependent0 two_cells0 one_load_cell1 load_dependent1 two_cells1 " ]; then
    pass "  ... every row's first case first"; else fail "  ... every row's first case first" "got '$order'"; fi
for row in drop:plate_gain@one_load_cell drop:plate_gain@load_dependent drop:plate_gain@two_cells; do
    ok_p=$(grep -c "^case [0-9]*/6: $row #[0-9]*: correct;" "$D/pg.err")
    ok_t=$(sed -n "s/^$row,2,\([0-9]*\),.*/\1/p" "$D/pg.md")
    if [ "$ok_p" = "$ok_t" ]; then pass "  ... $row: the lines' verdicts are the table's ($ok_t correct)"; else
        fail "  ... $row: lines and table agree" "lines $ok_p, table '$ok_t'"; fi
done

# --- --follow-up: the trial an undecided case asked for, recorded and diagnosed -----
# (selftest_follow.c) mat_layer@kelvin_voigt's landing case 1 is undecided between bone and
# mat_layer and asks for trial 1 at a faster touchdown; the follow-up records it with the same
# generator and hidden effect, and diagnoses the four. What they name is the generator's answer,
# not asserted here; the test holds the mechanism: the trial recorded is the one asked for, the
# four were diagnosed, and the matrix's own counts do not change.
expect_status "--follow-up outside --self-test is a usage error" 2 "$LANDING" diagnose --trial x.log --follow-up
expect_grep "  ... saying so" "$T_TMP/err" 'follow-up is an option of --self-test'
nice "$LANDING" diagnose --self-test --independent --only 'mat_layer@kelvin_voigt' --cases 2 --follow-up \
    --keep "$D/fu" --threads 1 >"$D/fu.md" 2>"$D/fu.err"
nice "$LANDING" diagnose --self-test --independent --only 'mat_layer@kelvin_voigt' --cases 2 --format csv \
    --threads 1 >"$D/nofu.csv" 2>/dev/null
fu=$(grep '^| mat_layer@kelvin_voigt | 1 | ' "$D/fu.md" | grep 'trial asked' -v | grep ' m/s ' | head -n 1)
v=$(printf '%s\n' "$fu" | sed -n 's/.* | trial \([0-9]\) at \([0-9.]*\) m\/s (\(slower\|faster\)) | .*/\1 \2/p')
if [ -n "$v" ]; then pass "--follow-up: the undecided case asked for a trial at another velocity ($v)"; else
    fail "--follow-up: the undecided case's row" "got '$fu'"; fi
if printf '%s\n' "$fu" | grep -Eq '\| (correct|other|nothing|undecided) \|$'; then
    pass "  ... and was diagnosed again with it ($(printf '%s\n' "$fu" | awk -F'|' '{print $7 "->" $10}'))"; else
    fail "  ... diagnosed again" "got '$fu'"; fi
probe=$(ls "$D"/fu/case-*-mat_layer_kelvin_voigt/4-*-probe.log.ini 2>/dev/null | head -n 1)
pv=$(sed -n 's/^vertical_velocity_mps = \([0-9.]*\) .*/\1/p' "$probe" 2>/dev/null)
if [ -n "$probe" ] && awk -v a="$pv" -v b="${v##* }" 'BEGIN { exit !(a + 0 > 0 && (a - b) ^ 2 < 1e-4) }'; then
    pass "  ... the trial recorded is the one asked for ($pv m/s)"; else
    fail "  ... the trial recorded" "sidecar '$probe' says '$pv', asked '${v##* }'"; fi
expect_grep "  ... with the hidden effect of the case" "$probe" '^effects = mat_layer@kelvin_voigt '
if [ -s "$(dirname "$probe")/follow-up/report.md" ]; then pass "  ... its report kept (--keep)"; else
    fail "  ... its report kept" "no follow-up/report.md"; fi
if [ "$(sed -n 's/^\(mat_layer@kelvin_voigt,.*\)$/\1/p' "$D/fu.md")" = "$(grep '^mat_layer@kelvin_voigt,' "$D/nofu.csv")" ] &&
    grep -q '^mat_layer@kelvin_voigt,' "$D/nofu.csv"; then
    pass "  ... the matrix's counts are those of the three trials (the same as without --follow-up)"; else
    fail "  ... the matrix's counts unchanged" "$(grep '^mat_layer@kelvin_voigt,' "$D/fu.md" "$D/nofu.csv")"; fi

# --- the reduced alternate-form matrix ----------------------------------------
expect_status "diagnose --effect-sizes --independent runs" 0 \
    nice "$LANDING" diagnose --effect-sizes --independent --only drop:mat_mass --threads 2
expect_grep "  ... with the sizes of a drop form" "$T_TMP/out" '^\| mat_mass@foam_split \| drop \| 4 \|'
nice "$LANDING" diagnose --self-test --independent --cases 1 --threads 2 >"$D/ind.md" 2>"$D/ind.err"
rc=$?
# kept beside the test logs: the matrix this run measured (its cases and confusion matrix)
mkdir -p "$BUILD/test-logs" && cp "$D/ind.md" "$BUILD/test-logs/diag_alt-matrix.md"
if [ "$(head -n 1 "$D/ind.md")" = "hidden_effect,trials,named_correctly,named_other,nothing_named,median_gap_left_pct,undecided" ]; then
    pass "independent self-test: the header (today's and 'undecided')"; else fail "independent self-test header" "got: $(head -n 1 "$D/ind.md")"; fi
# one case a row, but two for the landings' effect-free row (selftest_rows.c: 2 x the cases a row)
for row in plate_lowpass@butter4_causal,1 shock_delay@dispersive,1 mat_mass@foam_split,1 strength:ankle@angle_curve,1 \
    td_velocity@camera_scale,1 td_velocity@frame_rate,1 plate_gain@two_cells,1 plate_gain@one_load_cell,1 none,2 none:kinematic_error,1 \
    clock_offset@jitter,1 clock_offset@rate,1 clock_offset@receive_latency,1 drop:clock_offset@rate,1 \
    drop:mat_layer@kelvin_voigt,1 drop:none,1; do
    if grep -q "^$row," "$D/ind.md"; then pass "  ... row ${row%,*} (${row##*,} case(s))"; else fail "  ... row $row"; fi
done
expect_grep "  ... the confusion matrix" "$D/ind.md" '^\| hidden \\ named \|'
# every form's size solved per case (selftest_size.c): the target drawn in [2, 8]; a solved case
# reaches it, and its trials are the ones the sizing measured: the case's own base gap / floor is
# the ratio the sizing reached (both printed, the ratio to 0.1)
sz=$(awk -F'|' '$4 ~ /gap\/floor/ {
        s = $4; sub(/.*gap\/floor /, "", s); split(s, a, " "); got = a[1] + 0; want = a[3] + 0;
        n++; clipped = ($4 ~ /below it|above it/);
        split($7, g, "->"); gb = g[1] + 0; fl = $8 + 0;
        if (want < 2.0 - 1e-9 || want > 8.0 + 0.05) bad++;
        if (!clipped && got < want - 0.05) bad++;
        # both printed to 0.01: the quotient to 0.005 / fl + 0.005 / gb of itself
        tol = 0.051 + (fl > 0 && gb > 0 ? (gb / fl) * (0.0051 / fl + 0.0051 / gb) : 0);
        if (fl > 0 && (gb / fl < got - tol || gb / fl > got + tol)) bad++;
    } END { printf "%d %d", n, bad }' "$D/ind.md")
if [ "${sz%% *}" -ge 40 ] && [ "${sz##* }" -eq 0 ]; then
    pass "  ... sizes solved per case: the targets in [2, 8], reached, and the cases' own gap / floor ($sz)"; else
    fail "  ... sizes solved per case" "cases and inconsistent ones: '$sz'"; fi
grep -E '^(- |Run time)' "$D/ind.md" | sed 's/^/    /'
# The issue's criteria are printed and decide the exit status; host/diagnose/README.md reports
# which are not met and why. Guarded here: the verdict and the exit status agree, no case
# failed to run, and no false alarm beyond 5 % on the effect-free cases (met, and kept).
if { grep -q '^- PASS' "$D/ind.md" && [ "$rc" -eq 0 ]; } || { grep -q '^- FAIL' "$D/ind.md" && [ "$rc" -eq 1 ]; }; then
    pass "  ... the printed verdict and the exit status agree (exit $rc)"; else
    fail "  ... verdict and exit status" "exit $rc; $(grep -E '^- (PASS|FAIL)' "$D/ind.md")"; fi
expect_grep "  ... no case failed to run" "$D/ind.md" '^- errors: 0$'
alarm=$(sed -n 's/^- false alarms on effect-free cases (named or undecided): \([0-9]*\) of \([0-9]*\) .*/\1 \2/p' "$D/ind.md")
if [ -n "$alarm" ] && awk -v a="$alarm" 'BEGIN { split(a, x, " "); exit !(x[2] > 0 && x[1] * 20 <= x[2]) }'; then
    pass "  ... false alarms on effect-free cases <= 5 % ($alarm)"; else fail "  ... false alarms <= 5 %" "got '$alarm'"; fi
finish
