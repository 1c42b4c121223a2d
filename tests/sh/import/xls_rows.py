#!/usr/bin/python3
"""tests/sh/import/xls_rows.py — the c3d.org sample10 spreadsheet (TYPE-4.XLS)
read with python3-xlrd: its worked example of a TYPE-2 and a TYPE-4 plate.

usage: xls_rows.py XLS DIR
writes DIR/raw.csv (the unscaled analog rows), DIR/type4.csv and
DIR/type2.csv (the spreadsheet's outputs, N and N mm), DIR/scale4,
DIR/scale2 (its ANALOG:SCALE values) and DIR/cal (its CAL_MATRIX in the
order C3D stores it)."""
import sys
import xlrd

book = xlrd.open_workbook(sys.argv[1])
sh = book.sheet_by_name('C3D Force plate calculations')
d = sys.argv[2]
rows = [r for r in range(sh.nrows) if isinstance(sh.cell_value(r, 0), float) and sh.cell_value(r, 1) != '']
with open(d + '/raw.csv', 'w') as f:
    for r in rows:
        f.write(','.join(str(int(sh.cell_value(r, c))) for c in range(1, 7)) + '\n')
for name, c0 in (('type4', 9), ('type2', 16)):
    with open(d + '/' + name + '.csv', 'w') as f:
        for r in rows:
            f.write(','.join(repr(float(sh.cell_value(r, c))) for c in range(c0, c0 + 6)) + '\n')
open(d + '/scale2', 'w').write(','.join(repr(sh.cell_value(r, 13)) for r in range(5, 11)))
open(d + '/scale4', 'w').write(','.join(repr(sh.cell_value(r, 14)) for r in range(5, 11)))
# the CAL_MATRIX table (rows Fx'..Mz', columns Fx..Mz), stored row after row, as the sample's C3D file has it
cal = [repr(sh.cell_value(r, c)) for r in range(14, 20) for c in range(9, 15)]
open(d + '/cal', 'w').write(','.join(cal))
print(len(rows))
