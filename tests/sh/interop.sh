#!/bin/sh
# tests/sh/interop.sh — the rig bus in other people's tools (issue 16, item 4): cantools
# (a pinned copy, tests/vendor/python/README.md: Debian has no cantools package; for
# the tests only, never the product) and python-can (Debian's python3-can):
#   - data/can/landing-rig.dbc loads in cantools with strict checks, every message and
#     signal equal to hal/rig_bus.c's table;
#   - every frame of a stored trial and of the rig's output (rig --offline --pred-out),
#     read by python-can's candump reader, decodes in cantools as in rig_decode;
#     cantools' Fz of every sample equals `replay --csv`; cantools' largest PRED_GRF and its
#     time equal the rig's event log (replay --csv has no rows for the rig's output);
#   - python-can's candump reader and writer round-trip with `replay --record`
#     byte-identically (the interface named can0 as replay's recorder names it).
. tests/sh/lib.inc
D=$T_TMP
PY=/usr/bin/python3
export PYTHONPATH="$PWD/tests/vendor/python${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONDONTWRITEBYTECODE=1
CHK=tests/sh/interop/cantools_check.py
DBC=data/can/landing-rig.dbc
RC=${BUILD:-build}/tools/rig-check
T=data/trials/recorded/tsukahara.log

py() { # NAME ARGS...: one check of cantools_check.py
    name=$1; shift
    if out=$($PY $CHK "$@" 2>&1); then pass "$name: $out"; else fail "$name" "$out"; fi
}

if ! $PY -c 'import can, cantools' 2>"$D/imp.err"; then
    fail "python3-can and the pinned cantools import" "$(cat "$D/imp.err")"
    finish
    exit 1
fi
"$RC" bus >"$D/bus.csv"
py "cantools loads the DBC strictly, every signal as hal/rig_bus.c" dbc "$DBC" "$D/bus.csv"
"$RC" decode "$T" >"$D/t.ref"
py "a stored trial: cantools decodes every frame as rig_decode" decode "$DBC" "$T" "$D/t.ref"
"$LANDING" replay "$T" --csv "$D/t.csv" >/dev/null 2>&1
py "a stored trial: cantools' Fz is replay --csv's" replay "$DBC" "$T" "$D/t.csv"
expect_status "the rig's output (rig --offline --pred-out)" 0 "$LANDING" rig --offline "$T" --profile handspring-ramps --pred-out "$D/pred.log" --events "$D/pred.ev"
"$RC" decode "$D/pred.log" >"$D/pred.ref"
py "the rig's output: cantools decodes every PRED_* frame as rig_decode" decode "$DBC" "$D/pred.log" "$D/pred.ref"
n_pred=$(wc -l <"$D/pred.ref")
if [ "$n_pred" -ge 100 ]; then pass "the rig's output: $n_pred frames compared"; else fail "rig output frames" "$n_pred"; fi
# cantools' PRED_GRF against the rig's own event log: "peak predicted Fz X N at T ms"
ev=$(sed -n 's/^landing 1 ended .*: peak predicted Fz \([0-9.]*\) N at \([0-9]*\) ms.*/\1 \2/p' "$D/pred.ev")
# (the event log prints the model's value to 0.1 N; the frame carries it in PRED_GRF's 0.5 N
# steps: equal to within half a step, at the same ms)
same_peak() { # same_peak "CT_N CT_MS" "EV_N EV_MS"
    echo "$1 $2" | awk '{ d = $1 - $3; if (d < 0) d = -d; exit !(d <= 0.25 + 1e-9 && $2 == $4) }'
}
if ct=$($PY $CHK pred "$DBC" "$D/pred.log" 2>&1) && [ -n "$ev" ] && same_peak "$(echo "$ct" | cut -d' ' -f3,4)" "$ev"
then pass "the rig's output: cantools' largest PredFz and its time ($(echo "$ct" | cut -d' ' -f3) N at +$(echo "$ct" | cut -d' ' -f4) ms, $(echo "$ct" | cut -d' ' -f2) frames) are the event log's"
else fail "the rig's output: cantools' PRED_GRF peak against the event log" "cantools: $ct" "events: '$ev'"; fi
# an imported real trial too (plate frames only)
"$LANDING" import tests/data/real/vertical-jumps-fz/Dual-DJ-Fz.txt --rate 1000 --out "$D/dj.log" >/dev/null 2>&1
"$RC" decode "$D/dj.log" >"$D/dj.ref"
py "an imported real trial: cantools decodes every frame as rig_decode" decode "$DBC" "$D/dj.log" "$D/dj.ref"
"$LANDING" replay "$D/dj.log" --csv "$D/dj.csv" >/dev/null 2>&1
py "an imported real trial: cantools' Fz is replay --csv's" replay "$DBC" "$D/dj.log" "$D/dj.csv"
# python-can round trip
py "python-can reads and writes the stored trial" roundtrip "$T" "$D/pc.log"
expect_status "replay --record of python-can's file" 0 "$LANDING" replay "$D/pc.log" --record "$D/pc.rec"
sed 's/ synthetic / can0 /' "$T" >"$D/t.can0"
if cmp -s "$D/t.can0" "$D/pc.rec"; then pass "python-can's file, rewritten by replay --record, is the stored trial byte for byte"
else fail "python-can round trip" "$(cmp "$D/t.can0" "$D/pc.rec" 2>&1)"; fi
"$LANDING" replay "$T" --record "$D/t.rec" >/dev/null 2>&1
py "python-can reads replay --record's file" roundtrip "$D/t.rec" "$D/pc2.log"
if cmp -s "$D/pc.log" "$D/pc2.log"; then pass "python-can writes the same file from the stored trial and from replay's rewrite of it"
else fail "python-can of replay's rewrite" "$(cmp "$D/pc.log" "$D/pc2.log" 2>&1)"; fi
finish
