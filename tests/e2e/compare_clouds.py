#!/usr/bin/env python3
"""Compares the lagrangian fibre clouds two serial runs wrote into their time folders.

    compare_clouds.py CASE_A CASE_B LENGTH [--cloud NAME] [--min-times N]

Every time folder of either case that holds lagrangian/<cloud> (default cloud: fibers) must
be in both, with the same field files. In each, fiberId and segmentIndex must be equal
particle by particle (both runs write the segments in the same order), and the segment
centres (positions' coordinates are barycentric: unwrappedCentre instead) and frames
(orientation) are compared: prints
"<max |x_A - x_B| / LENGTH> <max |orientation_A - orientation_B|> <times> <particles>".
Exits 1 with a message when the folders, files, particle counts or ids differ, or fewer than
N (default 2) times are common. Reads ASCII fields (writeFormat ascii).
"""
import argparse
import pathlib
import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def clouds(case, cloud):
    out = {}
    for d in pathlib.Path(case).iterdir():
        c = d / "lagrangian" / cloud
        if d.is_dir() and re.fullmatch(r"[0-9.eE+-]+", d.name) and c.is_dir():
            out[float(d.name)] = c
    return out


def values(path):
    """The numbers of an OpenFOAM ASCII field file after its header: count, then values."""
    text = path.read_text()
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    body = re.sub(r"//.*", "", body)
    numbers = [float(x) for x in NUMBER.findall(body)]
    if not numbers:
        sys.exit(f"{path}: no values")
    return int(numbers[0]), numbers[1:]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("length", type=float)
    parser.add_argument("--cloud", default="fibers")
    parser.add_argument("--min-times", type=int, default=2)
    args = parser.parse_args()
    ca, cb = clouds(args.a, args.cloud), clouds(args.b, args.cloud)
    if set(ca) != set(cb):
        sys.exit(f"time folders with the cloud differ: {sorted(ca)} in {args.a}, {sorted(cb)} in {args.b}")
    if len(ca) < args.min_times:
        sys.exit(f"only {len(ca)} time folders hold the cloud (need {args.min_times})")
    worst_x = worst_r = 0.0
    particles = 0
    for t in sorted(ca):
        fa = sorted(p.name for p in ca[t].iterdir())
        fb = sorted(p.name for p in cb[t].iterdir())
        if fa != fb:
            sys.exit(f"t = {t:g}: field files differ: {fa} against {fb}")
        for name in ("fiberId", "segmentIndex"):
            if values(ca[t] / name) != values(cb[t] / name):
                sys.exit(f"t = {t:g}: {name} differs")
        n, xa = values(ca[t] / "unwrappedCentre")
        _, xb = values(cb[t] / "unwrappedCentre")
        _, ra = values(ca[t] / "orientation")
        _, rb = values(cb[t] / "orientation")
        if len(xa) != 3 * n or len(xb) != len(xa) or len(ra) != 9 * n or len(rb) != len(ra):
            sys.exit(f"t = {t:g}: {n} particles, but {len(xa)}, {len(xb)} centre and "
                     f"{len(ra)}, {len(rb)} orientation values")
        particles = max(particles, n)
        worst_x = max([worst_x] + [abs(p - q) / args.length for p, q in zip(xa, xb)])
        worst_r = max([worst_r] + [abs(p - q) for p, q in zip(ra, rb)])
    print(f"{worst_x:.3e} {worst_r:.3e} {len(ca)} {particles}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
