#!/usr/bin/python3
"""tests/sh/interop/cantools_check.py — the rig bus through cantools
(pinned copy in tests/vendor/python, for the tests only) and python-can
(Debian's python3-can).

usage:
  cantools_check.py dbc DBC BUS.csv       the DBC loads strictly; every message and
                                          signal equals hal/rig_bus.c's (rig-check bus)
  cantools_check.py decode DBC LOG REF    every frame of LOG (read by python-can's
                                          candump reader) decoded by cantools equals
                                          rig_decode's values (REF: rig-check decode LOG)
  cantools_check.py replay DBC LOG CSV    cantools' Fz of every FP_FORCE frame equals
                                          `replay --csv`'s fz_measured_n of its sample
  cantools_check.py pred DBC LOG          the PRED_GRF frames of LOG (the rig's output):
                                          prints "ok N PEAK_N MS", the largest PredFz and
                                          its time after the first PRED_GRF frame
  cantools_check.py roundtrip LOG OUT     python-can reads LOG and writes OUT
prints one "ok ..." line, or "FAIL ..." and exits 1."""
import sys

import can
import cantools


def fail(why):
    print('FAIL ' + why)
    sys.exit(1)


def check_dbc(dbc, bus_csv):
    db = cantools.database.load_file(dbc, strict=True)
    rows = [l.rstrip('\n').split(',') for l in open(bus_csv)][1:]
    n = 0
    for r in rows:
        mname, mid, dlc, sname, start, length, le, signed, scale, offset, unit = r
        m = db.get_message_by_frame_id(int(mid))
        if m.name != mname or m.length != int(dlc):
            fail('message %s: cantools has %s, DLC %d' % (mname, m.name, m.length))
        s = m.get_signal_by_name(sname)
        order = 'little_endian' if le == '1' else 'big_endian'
        got = (s.start, s.length, s.byte_order, s.is_signed, float(s.scale), float(s.offset), s.unit or '')
        want = (int(start), int(length), order, signed == '1', float(scale), float(offset), unit)
        if got != want:
            fail('%s.%s: cantools %r, rig_bus.c %r' % (mname, sname, got, want))
        n += 1
    total = sum(len(m.signals) for m in db.messages)
    if n != total:
        fail('rig_bus.c has %d signals, the DBC %d' % (n, total))
    print('ok %d messages, %d signals equal in cantools %s and hal/rig_bus.c' % (len(db.messages), n,
                                                                               cantools.__version__))


def check_decode(dbc, log, ref):
    db = cantools.database.load_file(dbc, strict=True)
    want = [l.rstrip('\n').split(',') for l in open(ref)]
    msgs = list(can.CanutilsLogReader(log))
    known = [m for m in msgs if m.arbitration_id in [x.frame_id for x in db.messages]]
    if len(known) != len(want):
        fail('%d frames on the bus in %s, rig_decode decoded %d' % (len(known), log, len(want)))
    worst = 0.0
    for m, w in zip(known, want):
        if int(w[1]) != m.arbitration_id:
            fail('line %s: id %x vs %s' % (w[0], m.arbitration_id, w[1]))
        msg = db.get_message_by_frame_id(m.arbitration_id)
        d = msg.decode(bytes(m.data), decode_choices=False)
        for s, v in zip(msg.signals, w[2:]):
            e = abs(float(d[s.name]) - float(v))
            if e > 1e-9 * max(1.0, abs(float(v))):
                fail('line %s, %s.%s: cantools %r, rig_decode %s' % (w[0], msg.name, s.name, d[s.name], v))
            worst = max(worst, e)
    print('ok %d frames of %s decoded alike by cantools and rig_decode (largest difference %g)' % (
        len(known), log.split('/')[-1], worst))


def check_replay(dbc, log, csv_path):
    db = cantools.database.load_file(dbc, strict=True)
    fp = db.get_message_by_name('FP_FORCE')
    rows = [l.rstrip('\n').split(',') for l in open(csv_path)]
    col = rows[0].index('fz_measured_n')
    by_index = {int(r[0]): float(r[col]) for r in rows[1:]}
    forces = [fp.decode(bytes(m.data))['Fz'] for m in can.CanutilsLogReader(log) if m.arbitration_id == 0x100]
    first = min(by_index)
    if len(forces) != len(by_index):
        fail('%d FP_FORCE frames, replay --csv has %d samples' % (len(forces), len(by_index)))
    for k, f in enumerate(forces):
        if abs(f - by_index[first + k]) > 0.05:  # replay --csv prints one decimal
            fail('sample %d: cantools Fz %r, replay --csv %r' % (first + k, f, by_index[first + k]))
    print('ok %d samples: cantools Fz = replay --csv fz_measured_n' % len(forces))


def check_pred(dbc, log):
    db = cantools.database.load_file(dbc, strict=True)
    pm = db.get_message_by_name('PRED_GRF')
    fr = [(m.timestamp, pm.decode(bytes(m.data))['PredFz']) for m in can.CanutilsLogReader(log)
          if m.arbitration_id == pm.frame_id]
    if not fr:
        fail('no PRED_GRF frame in %s' % log)
    t, peak = max(fr, key=lambda x: x[1])
    print('ok %d %.1f %.0f' % (len(fr), peak, (t - fr[0][0]) * 1000.0))


def roundtrip(log, out):
    msgs = list(can.CanutilsLogReader(log))
    with can.CanutilsLogWriter(out, channel='can0') as w:
        for m in msgs:
            m.channel = 'can0'  # the interface replay's recorder names
            w.on_message_received(m)
    print('ok python-can %s read and wrote %d frames' % (can.__version__, len(msgs)))


def main():
    a = sys.argv[1:]
    {'dbc': check_dbc, 'decode': check_decode, 'replay': check_replay, 'pred': check_pred,
     'roundtrip': roundtrip}[a[0]](*a[1:])


main()
