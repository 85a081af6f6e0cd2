#!/usr/bin/env python3
"""Largest relative difference of the numbers of two output trees, per file.

    python3 scripts/compare-numbers.py TREE_A TREE_B [--floor 1e-300]

For the trees scripts/compare-outputs.sh leaves (WORK_DIR/new, WORK_DIR/base): every file
present in both is split into numbers and the text between them; a file whose text differs
(not only its numbers) is reported as "text differs", one whose numbers all agree bit for bit
as identical (not listed). Otherwise the line gives the largest |a - b| / max(|a|, |b|) over
the file's numbers, the number of numbers that differ, and where the largest one is. This
tells a kernel change that moves results in the last bits (issue 22: X within 1e-12/2e-14)
from a change of layout or content (which compare-outputs.sh alone cannot tell apart).
Exit 0 when every file is identical, 1 otherwise.
"""
import argparse
import math
import os
import re
import sys

NUM = re.compile(rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf)(?:inity)?",
                 re.IGNORECASE)


def split(data):
    nums, text, last = [], [], 0
    for m in NUM.finditer(data):
        text.append(data[last:m.start()])
        nums.append(m.group(0))
        last = m.end()
    text.append(data[last:])
    return nums, text


def line_of(data, index):
    count = 0
    for m in NUM.finditer(data):
        if count == index:
            return data.count(b"\n", 0, m.start()) + 1
        count += 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--floor", type=float, default=1e-300,
                    help="|a|, |b| below this count as zero (their difference is absolute)")
    args = ap.parse_args()
    differ = 0
    only = []
    rows = []
    for root, _, files in os.walk(args.a):
        for name in sorted(files):
            pa = os.path.join(root, name)
            rel = os.path.relpath(pa, args.a)
            pb = os.path.join(args.b, rel)
            if not os.path.exists(pb):
                only.append(rel)
                continue
            da, db = open(pa, "rb").read(), open(pb, "rb").read()
            if da == db:
                continue
            differ += 1
            na, ta = split(da)
            nb, tb = split(db)
            if ta != tb or len(na) != len(nb):
                rows.append((math.inf, rel, "text differs"))
                continue
            worst, where, n = 0.0, 0, 0
            for i, (x, y) in enumerate(zip(na, nb)):
                if x == y:
                    continue
                n += 1
                try:
                    fx, fy = float(x), float(y)
                except ValueError:
                    worst, where = math.inf, i
                    continue
                if math.isnan(fx) or math.isnan(fy) or math.isinf(fx) or math.isinf(fy):
                    d = 0.0 if (math.isnan(fx) and math.isnan(fy)) or fx == fy else math.inf
                else:
                    scale = max(abs(fx), abs(fy))
                    d = abs(fx - fy) / scale if scale > args.floor else abs(fx - fy)
                if d > worst or n == 1:
                    worst, where = max(d, worst), i
            if n == 0:  # same values, other spelling (e.g. 1e-05 vs 1e-5)
                rows.append((0.0, rel, "numbers spelled differently, equal values"))
                continue
            rows.append((worst, rel, "max rel diff %.3g over %d differing numbers (line %d: %s vs %s)"
                         % (worst, n, line_of(da, where), na[where].decode(), nb[where].decode())))
    for rel in only:
        print("only in %s: %s" % (args.a, rel))
    for _, rel, what in sorted(rows, key=lambda r: (-r[0], r[1])):
        print("%s: %s" % (rel, what))
    if differ == 0 and not only:
        print("identical")
    return 0 if differ == 0 and not only else 1


if __name__ == "__main__":
    sys.exit(main())
