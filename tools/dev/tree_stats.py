#!/usr/bin/env python3
"""tree_stats.py [ROOT]: the tree's shape for docs/STATUS.md (issue 11's
before/after table): .c/.h files and lines per folder, the largest files,
the longest functions and how many exceed 80 lines.

Functions are found by brace depth (a '{' in column 0 after a line with a
'(' opens one), which is how this project formats C; string and character
literals and // comments are blanked first. Run it on a checkout:
    python3 tools/dev/tree_stats.py .            # this tree
    git worktree add --detach /tmp/old c7784bc && python3 tools/dev/tree_stats.py /tmp/old
"""
import os
import re
import sys

SRC_DIRS = ('core', 'hal', 'host', 'rig', 'target', 'fuzz', 'tests', 'tools', 'linker')


def functions(path):
    lines = open(path, encoding='utf-8', errors='replace').read().split('\n')
    out, depth, start = [], 0, None
    for i, line in enumerate(lines):
        s = re.sub(r'"(\\.|[^"\\])*"', '""', line)
        s = re.sub(r"'(\\.|[^'\\])*'", "''", s)
        s = re.sub(r'//.*', '', s)
        if depth == 0 and s.startswith('{') and i > 0:
            j = i - 1
            while j >= 0 and '(' not in lines[j]:
                j -= 1
            m = re.search(r'(\w+)\s*\(', lines[j]) if j >= 0 else None
            name, start = (m.group(1) if m else '?'), i
        depth += s.count('{') - s.count('}')
        if depth == 0 and start is not None and '}' in s:
            out.append((i - start + 1, name, path, start + 1))
            start = None
    return out


def folder_of(rel):
    parts = rel.split('/')
    if parts[0] == 'host' and len(parts) > 2:
        return 'host/' + parts[1]
    if parts[0] == 'tests' and len(parts) > 2:
        return 'tests/' + parts[1]
    return parts[0] if len(parts) > 1 else '.'


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else '.'
    per = {}
    files, funcs = [], []
    for top in SRC_DIRS:
        for dp, _, fn in os.walk(os.path.join(root, top)):
            for f in fn:
                if not f.endswith(('.c', '.h')):
                    continue
                p = os.path.join(dp, f)
                rel = os.path.relpath(p, root)
                n = sum(1 for _ in open(p, encoding='utf-8', errors='replace'))
                k = folder_of(rel)
                c, l = per.get(k, (0, 0))
                per[k] = (c + 1, l + n)
                files.append((n, rel))
                if f.endswith('.c'):
                    funcs += [(a, b, os.path.relpath(cpath, root), d) for a, b, cpath, d in functions(p)]
    print('folder,files,lines')
    for k in sorted(per):
        print(f'{k},{per[k][0]},{per[k][1]}')
    print('\nlargest files (lines):')
    for n, rel in sorted(files, reverse=True)[:6]:
        print(f'  {n} {rel}')
    funcs.sort(reverse=True)
    print('\nlongest functions (lines):')
    for n, name, rel, line in funcs[:8]:
        print(f'  {n} {name} ({rel}:{line})')
    print(f'\nfunctions over 80 lines: {sum(1 for f in funcs if f[0] > 80)} of {len(funcs)}')
    product = [f for f in funcs if f[2].split('/')[0] in ('core', 'hal', 'host', 'rig')]
    print(f'  of them in the product (core, hal, host, rig): {sum(1 for f in product if f[0] > 80)} of {len(product)}')
    for n, name, rel, line in product[:5]:
        print(f'  {n} {name} ({rel}:{line})')


if __name__ == '__main__':
    main()
