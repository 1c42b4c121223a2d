#!/usr/bin/python3
"""tests/sh/import/c3d_write.py — write a minimal C3D file (Intel, 16-bit
integer, one force plate, no points) from the rows of a CSV, for the
import tests: an independent writer of the format (written against the
C3D user guide, not against host/io/c3d.c).

usage: c3d_write.py OUT TYPE SCALES CAL|- ROWS.csv
  TYPE    2 or 4
  SCALES  six ANALOG:SCALE values, comma-separated
  CAL     36 CAL_MATRIX values (the order they are stored: first index
          fastest), comma-separated, or - for none
  ROWS    one frame a line: six raw analog integers
"""
import struct
import sys


def rec_group(gid, name):
    n = name.encode()
    return struct.pack('<bb', len(n), -gid) + n, b'\x00'  # name, then offset + desc


def param(gid, name, ptype, dims, data):
    n = name.encode()
    body = struct.pack('<bB', ptype, len(dims)) + bytes(dims) + data + b'\x00'
    head = struct.pack('<bb', len(n), gid) + n
    return head, body


def chars(s, width):
    return s.ljust(width)[:width].encode()


def main():
    out, ptype, scales, cal, rows_path = sys.argv[1:6]
    scales = [float(x) for x in scales.split(',')]
    cal = None if cal == '-' else [float(x) for x in cal.split(',')]
    rows = [[int(v) for v in l.split(',')] for l in open(rows_path) if l.strip()]
    data_block = 6
    recs = []
    groups = [(1, 'POINT'), (2, 'ANALOG'), (3, 'FORCE_PLATFORM')]
    for gid, name in groups:
        recs.append(('g', gid, name))
    P = []
    P.append(param(1, 'USED', 2, [], struct.pack('<h', 0)))
    P.append(param(1, 'SCALE', 4, [], struct.pack('<f', 1.0)))
    P.append(param(1, 'RATE', 4, [], struct.pack('<f', 1000.0)))
    P.append(param(1, 'DATA_START', 2, [], struct.pack('<h', data_block)))
    P.append(param(1, 'UNITS', -1, [2], chars('mm', 2)))
    P.append(param(1, 'Y_SCREEN', -1, [2], chars('+Z', 2)))
    P.append(param(2, 'USED', 2, [], struct.pack('<h', 6)))
    P.append(param(2, 'SCALE', 4, [6], struct.pack('<6f', *scales)))
    P.append(param(2, 'OFFSET', 2, [6], struct.pack('<6h', *([2047] * 6))))
    P.append(param(2, 'GEN_SCALE', 4, [], struct.pack('<f', 1.0)))
    P.append(param(2, 'RATE', 4, [], struct.pack('<f', 1000.0)))
    P.append(param(2, 'LABELS', -1, [4, 6], b''.join(chars(s, 4) for s in ['FX1', 'FY1', 'FZ1', 'MX1', 'MY1', 'MZ1'])))
    P.append(param(2, 'UNITS', -1, [4, 6], b''.join(chars(s, 4) for s in ['N', 'N', 'N', 'Nmm', 'Nmm', 'Nmm'])))
    P.append(param(3, 'USED', 2, [], struct.pack('<h', 1)))
    P.append(param(3, 'TYPE', 2, [1], struct.pack('<h', int(ptype))))
    P.append(param(3, 'ZERO', 2, [2], struct.pack('<2h', 0, 0)))
    P.append(param(3, 'CHANNEL', 2, [6, 1], struct.pack('<6h', 1, 2, 3, 4, 5, 6)))
    P.append(param(3, 'ORIGIN', 4, [3, 1], struct.pack('<3f', 0.0, 0.0, 0.0)))
    # corners 1..4 in the +x+y, -x+y, -x-y, +x-y quadrants: the plate frame is the lab's
    P.append(param(3, 'CORNERS', 4, [3, 4, 1], struct.pack('<12f', 232, 254, 0, -232, 254, 0, -232, -254, 0, 232, -254, 0)))
    if cal is not None:
        P.append(param(3, 'CAL_MATRIX', 4, [6, 6, 1], struct.pack('<36f', *cal)))
    sec = bytearray(struct.pack('<BBBB', 1, 0x50, 0, 84))
    items = [struct.pack('<bb', len(n), -g) + n.encode() for g, n in groups]
    blobs = []
    for gid, name in groups:
        head = struct.pack('<bb', len(name), -gid) + name.encode()
        blobs.append((head, b'\x00'))
    blobs += P
    for i, (head, body) in enumerate(blobs):
        last = i == len(blobs) - 1
        off = 0 if last else 2 + len(body)
        sec += head + struct.pack('<h', off) + body
    sec += b'\x00' * 2
    nblocks = (len(sec) + 511) // 512
    assert 2 + nblocks <= data_block, 'parameter section too long'
    sec[2] = data_block - 2
    sec = bytes(sec).ljust((data_block - 2) * 512, b'\x00')
    hdr = struct.pack('<BBHHHHHfHHf', 2, 0x50, 0, 6, 1, len(rows), 0, 1.0, data_block, 1, 1000.0).ljust(512, b'\x00')
    data = b''.join(struct.pack('<6h', *r) for r in rows)
    open(out, 'wb').write(hdr + sec + data)


main()
