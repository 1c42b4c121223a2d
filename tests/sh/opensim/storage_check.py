#!/usr/bin/python3
"""tests/sh/opensim/storage_check.py — read a file as OpenSim's Storage
reader does (an independent check of what host/io/storage.c writes):
header lines up to `endheader` with version=1, nRows, nColumns and
inDegrees; a tab-separated line of labels starting with `time`; nRows
rows of nColumns numbers; time strictly increasing. With --csv the file
is the CSV of the same table and is compared value by value.

usage: storage_check.py FILE.mot [--in-degrees yes|no] [--labels a,b,...] [--csv FILE.csv]
prints "ok ROWS COLUMNS MAX(column 2) ..." or "FAIL why" (exit 1)."""
import math
import sys


def fail(why):
    print('FAIL ' + why)
    sys.exit(1)


def read_mot(path):
    lines = open(path, newline='').read().split('\n')
    if lines and lines[-1] == '':
        lines.pop()
    try:
        end = [l.strip() for l in lines].index('endheader')
    except ValueError:
        fail('no endheader line')
    head = {}
    for l in lines[1:end]:
        if '=' in l:
            k, v = l.split('=', 1)
            head[k.strip()] = v.strip()
    for k in ('version', 'nRows', 'nColumns', 'inDegrees'):
        if k not in head:
            fail('header key %s missing' % k)
    if head['version'] != '1':
        fail('version=%s' % head['version'])
    labels = lines[end + 1].split('\t')
    rows = [l.split('\t') for l in lines[end + 2:]]
    nr, nc = int(head['nRows']), int(head['nColumns'])
    if labels[0] != 'time':
        fail('first column %r, not time' % labels[0])
    if len(labels) != nc:
        fail('%d labels, nColumns=%d' % (len(labels), nc))
    if len(rows) != nr:
        fail('%d rows, nRows=%d' % (len(rows), nr))
    vals = []
    for i, r in enumerate(rows):
        if len(r) != nc:
            fail('row %d has %d fields' % (i + 1, len(r)))
        v = [float(x) for x in r]
        if any(not math.isfinite(x) for x in v):
            fail('row %d: not a finite number' % (i + 1))
        if vals and not v[0] > vals[-1][0]:
            fail('time does not increase at row %d' % (i + 1))
        vals.append(v)
    return head, labels, vals


def main():
    a = sys.argv[1:]
    path = a.pop(0)
    head, labels, vals = read_mot(path)
    while a:
        o = a.pop(0)
        if o == '--in-degrees' and head['inDegrees'] != a.pop(0):
            fail('inDegrees=%s' % head['inDegrees'])
        elif o == '--labels':
            want = a.pop(0).split(',')
            if labels != want:
                fail('labels %s, wanted %s' % (','.join(labels), ','.join(want)))
        elif o == '--csv':
            c = [l.rstrip('\n').split(',') for l in open(a.pop(0))]
            if c[0] != labels or len(c) - 1 != len(vals):
                fail('the CSV has other labels or rows')
            for i, r in enumerate(c[1:]):
                for x, y in zip(r, vals[i]):
                    if abs(float(x) - y) > 1e-9 * max(1.0, abs(y)):
                        fail('the CSV differs at row %d' % (i + 1))
    print('ok %d %d %s' % (len(vals), len(labels), ' '.join('%.6g' % max(v[c] for v in vals) for c in range(1, len(labels)))))


main()
