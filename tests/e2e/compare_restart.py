#!/usr/bin/env python3
"""Compares a restarted run of the shear box with the uninterrupted one.

    compare_restart.py FULL RESTART T MIN_ROWS

reads fibre 0's time series (postProcessing/fibers/*/fiber0.dat, every start time's file) of
both cases, takes the times after T that both have (at least MIN_ROWS) and prints
"<max |e_full - e_restart| / L> <rows>", L = 1.4 mm (the tutorial's fibre). Exits 1 with a
message when there are fewer common times.
"""
import pathlib
import sys

LENGTH = 1.4e-3


def series(case):
    rows = {}
    for f in sorted(pathlib.Path(case, "postProcessing", "fibers").glob("*/fiber0.dat")):
        for line in f.read_text().splitlines():
            if line.strip() and not line.startswith("#"):
                r = [float(x) for x in line.split()]
                rows[round(r[0], 6)] = r
    return rows


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    full, restart = series(sys.argv[1]), series(sys.argv[2])
    after, least = float(sys.argv[3]), int(sys.argv[4])
    common = sorted(t for t in restart if t in full and t > after)
    if len(common) < least:
        sys.exit(f"only {len(common)} common times after t = {after:g} (need {least})")
    worst = max(max(abs(x - y) for x, y in zip(full[t][2:5], restart[t][2:5])) for t in common)
    print(f"{worst / LENGTH:.3e} {len(common)}")


main()
