#!/usr/bin/env python3
"""Compares every fibre's time series of two runs (postProcessing/fibers/<start>/fiber*.dat).

    compare_fibre_series.py CASE_A CASE_B [--length L] [--min-rows N] [--after T]

For each fibre of A, B's rows (those after time T with --after; else all of them, and then as
many as A's) are compared with A's rows of the same time: the centre and the end-to-end vector.
Prints "<max difference / L> <rows compared> <fibres of A cut by x = 0 in its first row>
<fibres>". Exits 1 with a message when a fibre's series is missing, a time of B is not in A, or
a fibre has fewer than N rows compared (default 1).
"""
import argparse
import pathlib
import sys

NAMES = ("centre_x", "centre_y", "centre_z", "endToEnd_x", "endToEnd_y", "endToEnd_z")


def rows(case, fibre):
    """The fibre's rows by time (rounded to 1e-6 s), the series of every start time."""
    out = {}
    for path in sorted((case / "postProcessing" / "fibers").glob(f"*/{fibre}")):
        cols = None
        for line in open(path):
            if line.startswith("# Time"):
                cols = line[1:].split()
            elif not line.startswith("#") and line.strip():
                row = line.split()
                out[round(float(row[0]), 6)] = [float(row[cols.index(n)]) for n in NAMES]
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("a", type=pathlib.Path)
    parser.add_argument("b", type=pathlib.Path)
    parser.add_argument("--length", type=float, default=1e-3)
    parser.add_argument("--min-rows", type=int, default=1)
    parser.add_argument("--after", type=float)
    args = parser.parse_args()
    fibres = sorted({p.name for p in (args.a / "postProcessing" / "fibers").glob("*/fiber*.dat")})
    worst, count, cut = 0.0, 0, 0
    for name in fibres:
        ra, rb = rows(args.a, name), rows(args.b, name)
        if args.after is None:
            times = sorted(rb)
            if len(ra) != len(rb):
                sys.exit(f"{name}: {len(ra)} rows against {len(rb)}")
        else:
            times = [t for t in sorted(rb) if t > args.after + 1e-9]
        if len(times) < args.min_rows:
            sys.exit(f"{name}: {len(times)} rows compared, fewer than {args.min_rows}")
        for t in times:
            if t not in ra:
                sys.exit(f"{name}: time {t} of {args.b} is not in {args.a}")
            worst = max(worst, max(abs(p - q) for p, q in zip(ra[t], rb[t])) / args.length)
        count += len(times)
        first = ra[min(ra)]
        cut += abs(first[0]) < 0.5 * abs(first[3])
    print(f"{worst:.3e} {count} {cut} {len(fibres)}")


if __name__ == "__main__":
    main()
