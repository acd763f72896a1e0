#!/usr/bin/env python3
"""Compares fibre 0's end-to-end vector between two runs of the shear box.

    compare_series.py ROOT A B [--min-rows N]

reads ROOT/A and ROOT/B's postProcessing/fibers/<start>/fiber0.dat (the first start time's file),
checks that both have the same number of rows (at least N, default 800) and prints
"<max |e_A - e_B| / L> <max |e_y(A)| / L> <rows>", L = 1.4 mm (the tutorial's fibre). The largest
|e_y| / L says whether the fibre turned, so that the comparison is not between two fibres at rest.
Exits 1 with a message on a row mismatch.
"""
import argparse
import pathlib
import sys

LENGTH = 1.4e-3


def series(root, run):
    files = sorted((root / run / "postProcessing" / "fibers").glob("*/fiber0.dat"))
    if not files:
        sys.exit(f"no postProcessing/fibers/*/fiber0.dat in {root / run}")
    rows = [line.split() for line in files[0].read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    return [[float(x) for x in r] for r in rows]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("root", type=pathlib.Path)
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--min-rows", type=int, default=800)
    args = parser.parse_args()
    a, b = series(args.root, args.a), series(args.root, args.b)
    if len(a) != len(b) or len(a) < args.min_rows:
        sys.exit(f"rows: {args.a} {len(a)}, {args.b} {len(b)} (need equal and >= {args.min_rows})")
    worst = max(max(abs(x - y) for x, y in zip(r[2:5], s[2:5])) for r, s in zip(a, b))
    turn = max(abs(r[3]) for r in a) / LENGTH
    print(f"{worst / LENGTH:.3e} {turn:.3f} {len(a)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
