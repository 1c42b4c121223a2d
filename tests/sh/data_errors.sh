#!/bin/sh
# Each kind of bad data file gives a clear file:line error, a non-zero exit
# and no crash. Works on copies of data/ passed with --data.
. tests/sh/lib.inc

fresh() { rm -rf "$T_TMP/d"; mkdir -p "$T_TMP/d"; cp -r data "$T_TMP/d/"; }
M="$T_TMP/d/data/mat/ch3-models.ini"
TB="$T_TMP/d/data/thesis/ch3-tables.ini"
line_of() { grep -n -- "$2" "$1" | head -n 1 | cut -d: -f1; }

# case NAME FILE EXPECTED_REGEX  (the edit has been made by the caller)
bad_case() {
    "$LANDING" mat-tables --data "$T_TMP/d" >"$T_TMP/out" 2>"$T_TMP/err"
    rc=$?
    if [ "$rc" -eq 1 ] && grep -Eq "$2" "$T_TMP/err"; then pass "$1"
    elif [ "$rc" -gt 128 ]; then fail "$1" "crashed (signal $((rc - 128)))"
    else fail "$1" "exit $rc, wanted 1 and /$2/" "$(head -c 600 "$T_TMP/err")"; fi
}

fresh
expect_status "pristine copy of data/ loads" 0 "$LANDING" mat-tables --data "$T_TMP/d"

fresh; n=$(line_of "$M" 'spring.0.stiffness_n_per_m = 84183.6')
sed -i 's/spring.0.stiffness_n_per_m = 84183.6/spring.0.stifness_n_per_m = 84183.6/' "$M"
bad_case "misspelt (unknown) key -> file:line" "ch3-models.ini:$n: error: unknown key 'spring.0.stifness_n_per_m'"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i 's/spring.0.damping = 5700 /spring.0.damping = 57O0 /' "$M"
bad_case "non-numeric value -> file:line" "ch3-models.ini:$n: error: 'spring.0.damping' must be a number"

fresh; n=$(line_of "$M" 'impactor_mass_kg = 24 ')
sed -i "${n}s/impactor_mass_kg = 24 /impactor_mass_kg = -24 /" "$M"
bad_case "out-of-range value -> file:line" "ch3-models.ini:$n: error: 'impactor_mass_kg' = -24 is out of range"

fresh; n=$(line_of "$M" 'dt_s = 1e-5')
sed -i "${n}s/dt_s = 1e-5 /dt_s = nan /" "$M"
bad_case "nan is not a finite number -> file:line" "ch3-models.ini:$n: error: 'dt_s' = 'nan' is not a finite number"

fresh; n=$(line_of "$M" 'spring.0.law = hunt_crossley')
sed -i "${n}s/spring.0.law = hunt_crossley /spring.0.law = hooke /" "$M"
bad_case "unknown enum word -> file:line" "ch3-models.ini:$n: error: 'spring.0.law' = 'hooke' is not one of"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i "${n}s/spring.0.damping = 5700 /spring.0.damping = /" "$M"
bad_case "missing value -> file:line" "ch3-models.ini:$n: error: key 'spring.0.damping' has no value"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i "${n}s/;.*//" "$M"
bad_case "value without a thesis source -> file:line" "ch3-models.ini:$n: error: value of 'spring.0.damping' has no source"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i "${n}a spring.0.damping = 5800 ; duplicate" "$M"
bad_case "duplicate key -> file:line of the second" "ch3-models.ini:$((n + 1)): error: duplicate key 'spring.0.damping' in \[model.1\] \(first at line $n\)"

fresh; printf '\n[model.1]\ntitle = again ; x\n' >>"$M"; n=$(wc -l <"$M"); n=$((n - 1))
bad_case "duplicate section -> file:line" "ch3-models.ini:$n: error: duplicate section \[model.1\]"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i "${n}d" "$M"
bad_case "missing required key -> section line" "ch3-models.ini:[0-9]+: error: \[model.1\] is missing required key 'spring.0.damping'"

fresh; n=$(line_of "$M" '^\[model.2\]')
sed -i "${n}s/\[model.2\]/[model.2/" "$M"
bad_case "section header without ] -> file:line" "ch3-models.ini:$n: error: section header without closing"

fresh; sed -i '1i orphan_key = 1 ; nowhere' "$M"
bad_case "key outside any section -> file:line" "ch3-models.ini:1: error: key outside any \[section\]"

fresh; n=$(line_of "$M" 'spring.0.damping = 5700')
sed -i "${n}s/.*/this line has no equals sign/" "$M"
bad_case "line that is not key = value -> file:line" "ch3-models.ini:$n: error: expected 'key = value ; source'"

fresh; n=$(line_of "$TB" 'velocity_mps = 4.30')
sed -i "${n}s/velocity_mps = 4.30 /velocity_mps = fast /" "$TB"
bad_case "bad number in the thesis tables -> file:line" "ch3-tables.ini:$n: error: 'velocity_mps' must be a number"

fresh; n=$(line_of "$TB" 'peak_force_n = 5797')
sed -i "${n}a peak_force_kn = 5.797 ; Table 3.14" "$TB"
bad_case "unknown key in the thesis tables -> file:line" "ch3-tables.ini:$((n + 1)): error: unknown key 'peak_force_kn'"

fresh; rm "$M"
bad_case "missing file -> named, no crash" "ch3-models.ini: error: cannot open"

fresh; head -c 300 /dev/urandom >"$M"; printf '\0\0' >>"$M"
bad_case "binary garbage -> reported, no crash" "ch3-models.ini"

fresh; printf '[model.1]\ntitle = %5000s ; x\n' x >"$M"
bad_case "overlong line -> file:line" "ch3-models.ini:2: error: line longer than"
finish
