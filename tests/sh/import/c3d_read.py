#!/usr/bin/python3
"""tests/sh/import/c3d_read.py — an independent C3D reader for the tests (issue 16): it
shares no code with host/io/c3d*.c and decodes the numbers from their definitions
(Intel: little-endian IEEE; SGI/MIPS: big-endian IEEE; DEC: little-endian int16 and
VAX F floats decoded bit by bit: sign, 8-bit exponent biased by 128, a 0.1f mantissa,
the 16-bit word holding the sign and exponent first).

usage: c3d_read.py FILE.c3d ANALOG.csv POINTS.csv
writes every analog channel in physical units, (raw - ANALOG:OFFSET) x ANALOG:SCALE x
ANALOG:GEN_SCALE, as `t_s,LABEL...`, and every marker in metres (POINT:UNITS mm, x
POINT:SCALE for integer data; empty where the residual word is negative) as
`frame,t_s,NAME_x_m,...`, the forms `landing import --analog` and the sidecar's
points file use; prints "PROCESSOR int|float POINTS CHANNELS FRAMES"."""
import struct
import sys


def vax_f(b):
    w0 = b[0] | b[1] << 8          # sign, exponent, the mantissa's top 7 bits
    w1 = b[2] | b[3] << 8          # the mantissa's low 16 bits
    e = (w0 >> 7) & 0xFF
    if e == 0:
        return 0.0
    frac = ((w0 & 0x7F) << 16) | w1
    v = (0.5 + frac / float(1 << 24)) * 2.0 ** (e - 128)
    return -v if w0 & 0x8000 else v


class C3D:
    def __init__(self, path):
        self.b = open(path, 'rb').read()
        pblock = self.b[0]
        ps = (pblock - 1) * 512
        self.proc = self.b[ps + 3] - 83     # 1 Intel, 2 DEC, 3 SGI
        if self.proc not in (1, 2, 3):
            raise SystemExit('processor byte %d' % self.b[ps + 3])
        self.big = self.proc == 3
        self.params = {}
        # records are followed to the end marker, not cut at the block count (FP1.C3D understates it)
        self.read_params(ps + 4, len(self.b))

    def i16(self, at):
        return struct.unpack('>h' if self.big else '<h', self.b[at:at + 2])[0]

    def f32(self, at):
        if self.proc == 2:
            return vax_f(self.b[at:at + 4])
        return struct.unpack('>f' if self.big else '<f', self.b[at:at + 4])[0]

    def read_params(self, at, end):
        groups = {}
        records = []
        while at < end:
            n = struct.unpack('b', self.b[at:at + 1])[0]
            gid = struct.unpack('b', self.b[at + 1:at + 2])[0]
            if n == 0:
                break
            name = self.b[at + 2:at + 2 + abs(n)].decode('ascii').upper()
            off_at = at + 2 + abs(n)
            nxt = self.i16(off_at)
            if gid < 0:
                groups[-gid] = name
            else:
                records.append((gid, name, off_at + 2))
            if nxt == 0:
                break
            at = off_at + nxt
        for gid, name, p in records:
            t = struct.unpack('b', self.b[p:p + 1])[0]
            nd = self.b[p + 1]
            dims = list(self.b[p + 2:p + 2 + nd])
            d = p + 2 + nd
            count = 1
            for x in dims:
                count *= x
            self.params[groups.get(gid, '#%d' % gid) + ':' + name] = (t, dims, d, count)

    def num(self, key, i=0):
        t, dims, d, count = self.params[key]
        if t == 2:
            return self.i16(d + 2 * i)
        if t == 4:
            return self.f32(d + 4 * i)
        if t == 1:
            return struct.unpack('b', self.b[d + i:d + i + 1])[0]
        raise SystemExit('%s is not a number' % key)

    def strs(self, key):
        t, dims, d, count = self.params[key]
        ln = dims[0]
        n = count // ln if ln else 0
        return [self.b[d + k * ln:d + (k + 1) * ln].decode('ascii').strip() for k in range(n)]


def main():
    f = C3D(sys.argv[1])
    n_pts = f.num('POINT:USED')
    n_an = f.num('ANALOG:USED')
    scale_p = f.num('POINT:SCALE')
    is_float = scale_p < 0
    w = 4 if is_float else 2
    rate = f.num('POINT:RATE')
    arate = f.num('ANALOG:RATE')
    per = int(round(arate / rate))
    start = f.num('POINT:DATA_START') & 0xFFFF
    if start == 0:
        start = f.i16(16)
    first, last = f.i16(6), f.i16(8)
    n_fr = last - first + 1
    fbytes = (4 * n_pts + n_an * per) * w
    off = [f.num('ANALOG:OFFSET', c) for c in range(n_an)]
    sc = [f.num('ANALOG:SCALE', c) for c in range(n_an)]
    gen = f.num('ANALOG:GEN_SCALE')
    labels = f.strs('ANALOG:LABELS')[:n_an]
    plabels = f.strs('POINT:LABELS')[:n_pts]
    units = f.strs('POINT:UNITS')[0].lower() if 'POINT:UNITS' in f.params else 'mm'
    to_m = 0.001 if units == 'mm' else 1.0
    val = f.f32 if is_float else f.i16
    base = (start - 1) * 512
    with open(sys.argv[2], 'w') as a, open(sys.argv[3], 'w') as p:
        a.write('t_s,' + ','.join(labels) + '\n')
        p.write('frame,t_s' + ''.join(',%s_x_m,%s_y_m,%s_z_m' % (x, x, x) for x in plabels) + '\n')
        for fr in range(n_fr):
            at = base + fr * fbytes
            row = ['%d' % fr, '%.9f' % (fr / rate)]
            for i in range(n_pts):
                q = at + 4 * i * w
                res = val(q + 3 * w)
                for dd in range(3):
                    v = val(q + dd * w) * (1.0 if is_float else scale_p)
                    row.append('%.9g' % (v * to_m) if res >= 0 else '')
            p.write(','.join(row) + '\n')
            for k in range(per):
                q = at + 4 * n_pts * w + k * n_an * w
                vals = [(val(q + c * w) - off[c]) * sc[c] * gen for c in range(n_an)]
                a.write('%.9f,' % ((fr * per + k) / arate) + ','.join('%.12g' % v for v in vals) + '\n')
    print('%s %s %d %d %d' % (['Intel', 'DEC', 'SGI'][f.proc - 1], 'float' if is_float else 'int', n_pts, n_an, n_fr))


main()
