#!/usr/bin/env python3
"""Compares the fibre polylines of two VTK series (the core's .vtp.series: the function
object's VTK/<cloud>/<cloud>.vtp.series, the standalone runner's fibers.vtp.series).

    compare_polylines.py SERIES_A SERIES_B LENGTH [--min-files N] [--after T]

At every time both series hold (from T on, default all; times equal to 1e-9 s), the two
files must hold the same number of points (the fibres' ends and joints, whole: the core
writes unwrapped positions); prints
"<max |x_A - x_B| / LENGTH over all points and times> <common times> <largest x of B>"
(the largest x says how far the fibres travelled, e.g. past a cyclic patch).
Exits 1 with a message when fewer than N (default 2) times are common or the point counts
differ. Reads the binary (base64, UInt64 header) Float64 points the core writes.
"""
import argparse
import base64
import json
import math
import pathlib
import re
import struct
import sys


def points(path):
    text = path.read_text()
    m = re.search(r"<Points>\s*<DataArray[^>]*>([^<]*)</DataArray>", text)
    if not m:
        sys.exit(f"{path}: no <Points> data array")
    head = m.group(0)[: m.group(0).index(">", m.group(0).index("<DataArray")) + 1]
    if 'type="Float64"' not in head or 'format="binary"' not in head:
        sys.exit(f"{path}: points are not binary Float64 ({head})")
    raw = base64.b64decode(m.group(1).strip())
    (nbytes,) = struct.unpack_from("<Q", raw, 0)
    values = struct.unpack_from(f"<{nbytes // 8}d", raw, 8)
    return [values[i:i + 3] for i in range(0, len(values), 3)]


def series(path):
    entries = json.loads(path.read_text())["files"]
    return [(float(e["time"]), path.parent / e["name"]) for e in entries]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a", type=pathlib.Path)
    parser.add_argument("b", type=pathlib.Path)
    parser.add_argument("length", type=float)
    parser.add_argument("--min-files", type=int, default=2)
    parser.add_argument("--after", type=float, default=-math.inf)
    args = parser.parse_args()
    a, b = series(args.a), series(args.b)
    worst, common, largest_x = 0.0, 0, -math.inf
    for ta, fa in a:
        if ta < args.after - 1e-9:
            continue
        match = [fb for tb, fb in b if abs(ta - tb) <= 1e-9]
        if not match:
            continue
        pa, pb = points(fa), points(match[0])
        if len(pa) != len(pb):
            sys.exit(f"t = {ta}: {fa.name} has {len(pa)} points, {match[0].name} {len(pb)}")
        worst = max([worst] + [math.dist(p, q) for p, q in zip(pa, pb)])
        largest_x = max([largest_x] + [q[0] for q in pb])
        common += 1
    if common < args.min_files:
        sys.exit(f"only {common} common times in {args.a} and {args.b} (need {args.min_files})")
    print(f"{worst / args.length:.3e} {common} {largest_x:.6e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
