#!/usr/bin/env python3
"""Compares every fibre's time series of two runs, row by row.

    compare_fibres.py REFERENCE RUN [--after T] [--length L] [--tolerance TOL] [--min-rows N]

reads every postProcessing/fibers/<start>/fiber<N>.dat of both cases (all start folders:
a restarted run continues in a folder of its own), keys the rows by (fibre, time) and takes
those with time > T (default: all). Both runs must hold the same rows, at least N of them
(default 1). Prints "<max |e_RUN - e_REF| / L> <fibres off by more than TOL> <rows> <fibres>",
e the end-to-end vector and L the fibres' length (default 1.4e-3 m, the tutorials' fibre).
Exits 1 with a message when the rows differ.
"""
import argparse
import pathlib
import sys


def series(case, after):
    files = sorted(pathlib.Path(case, "postProcessing", "fibers").glob("*/fiber*.dat"))
    files = [f for f in files if f.stem[5:].isdigit()]
    if not files:
        sys.exit(f"no postProcessing/fibers/*/fiber<N>.dat in {case}")
    rows = {}
    for f in files:
        fibre = int(f.stem[5:])
        for line in f.read_text().splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            values = [float(x) for x in line.split()]
            if after is None or values[0] > after + 1e-9:
                rows[(fibre, round(values[0], 9))] = values[2:5]
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reference")
    parser.add_argument("run")
    parser.add_argument("--after", type=float, default=None)
    parser.add_argument("--length", type=float, default=1.4e-3)
    parser.add_argument("--tolerance", type=float, default=1e-10)
    parser.add_argument("--min-rows", type=int, default=1)
    args = parser.parse_args()
    a, b = series(args.reference, args.after), series(args.run, args.after)
    if set(a) != set(b):
        only_a, only_b = sorted(set(a) - set(b)), sorted(set(b) - set(a))
        sys.exit(f"rows differ: {len(a)} in {args.reference}, {len(b)} in {args.run}; "
                 f"only in the first {only_a[:3]}, only in the second {only_b[:3]}")
    if len(a) < args.min_rows:
        sys.exit(f"only {len(a)} rows (need {args.min_rows})")
    worst = {}
    for key, e in a.items():
        d = max(abs(x - y) for x, y in zip(e, b[key])) / args.length
        worst[key[0]] = max(worst.get(key[0], 0.0), d)
    off = sum(1 for d in worst.values() if d > args.tolerance)
    print(f"{max(worst.values()):.3e} {off} {len(a)} {len(worst)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
