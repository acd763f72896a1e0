#!/usr/bin/env python3
"""Checks that no fibre of a shear-box case is inside a wall, and what stuck fibres do.

    check_walls.py CASE TIME... [--stuck-held T0 T1] [--reference CASE2]

The shear box has its walls at y = -5 mm and +5 mm. Reads the cloud CASE/<TIME>/lagrangian/fibers
(ASCII: unwrappedCentre, orientation, length, diameter, fiberId, segmentIndex) at each TIME and
checks every segment's capsule (the two ends of its axis, radius d/2) lies inside
(|y| + d/2 <= 5 mm + 1e-6 d). Prints the smallest gap to a wall over all times, in diameters.
With --stuck-held T0 T1: the fibres the restart properties of T1 list as stuck
(uniform/lagrangian/fibers/fiberCloudProperties, stuckFibers: fibre, segment in turn) hold that
segment's centre from T0 to T1 (1e-12 m), and there is at least one. With --reference, the
segment centres at the last TIME equal CASE2's to 1e-12 m.
"""
import argparse
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_fields import read_list  # noqa: E402

WALL = 0.005


def cloud(case, time):
    d = case / time / "lagrangian" / "fibers"
    ids = [int(x) for x in read_list(d / "fiberId", 1)]
    seg = [int(x) for x in read_list(d / "segmentIndex", 1)]
    centre = read_list(d / "unwrappedCentre", 3)
    frame = read_list(d / "orientation", 9)
    length = read_list(d / "length", 1)
    diameter = read_list(d / "diameter", 1)
    return {(f, s): (c, (o[2], o[5], o[8]), l, dd)
            for f, s, c, o, l, dd in zip(ids, seg, centre, frame, length, diameter)}


def stuck(case, time):
    p = case / time / "uniform" / "lagrangian" / "fibers" / "fiberCloudProperties"
    if not p.exists():
        return {}
    m = re.search(r"stuckFibers\s+(?:List<label>\s+)?(\d+)\s*\(([^)]*)\)", p.read_text())
    if not m:
        return {}
    v = [int(x) for x in m.group(2).split()]
    return dict(zip(v[0::2], v[1::2]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case", type=pathlib.Path)
    parser.add_argument("times", nargs="+")
    parser.add_argument("--stuck-held", nargs=2)
    parser.add_argument("--reference", type=pathlib.Path)
    args = parser.parse_args()
    smallest = float("inf")
    for t in args.times:
        segs = cloud(args.case, t)
        if not segs:
            sys.exit(f"{t}: no segments")
        for (f, s), (c, z, l, d) in segs.items():
            for sign in (-0.5, 0.5):
                y = c[1] + sign * l * z[1]
                gap = (WALL - abs(y) - 0.5 * d) / d
                smallest = min(smallest, gap)
                if gap < -1e-6:
                    sys.exit(f"t = {t}: fibre {f} segment {s} is {-gap:.3e} diameters inside a wall")
    print(f"smallest gap to a wall {smallest:.3e} diameters")
    if args.stuck_held:
        t0, t1 = args.stuck_held
        held = stuck(args.case, t1)
        before = stuck(args.case, t0)
        a, b = cloud(args.case, t0), cloud(args.case, t1)
        checked = 0
        for f, s in held.items():
            if before.get(f) != s:
                continue
            moved = max(abs(x - y) for x, y in zip(a[(f, s)][0], b[(f, s)][0]))
            if moved > 1e-12:
                sys.exit(f"stuck fibre {f}: segment {s} moved {moved:.3e} m from {t0} to {t1}")
            checked += 1
        if checked == 0:
            sys.exit(f"no fibre stuck at {t0} and {t1} (stuck at {t1}: {held})")
        print(f"{len(held)} fibres stuck at {t1}; {checked} held their segment since {t0}")
    if args.reference:
        a = cloud(args.case, args.times[-1])
        b = cloud(args.reference, args.times[-1])
        if sorted(a) != sorted(b):
            sys.exit("segments differ from the reference's")
        worst = max(max(abs(x - y) for x, y in zip(a[k][0], b[k][0])) for k in a)
        if worst > 1e-12:
            sys.exit(f"segment centres differ from the reference by {worst:.3e} m")
        print(f"equal to the reference ({worst:.1e} m)")


if __name__ == "__main__":
    main()
