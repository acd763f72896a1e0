#!/usr/bin/env python3
"""Checks the tension and bending moment a shear-box case writes, at one time, against each other.

    check_internal_loads.py CASE TIME [--reference CASE2] [--mu-bar VALUE]

Reads the cloud CASE/TIME/lagrangian/fibers (ASCII; fields fiberId, segmentIndex, tension,
bendingMoment) and the row at TIME of postProcessing/fibers/<start>/fiber<i>.dat, and checks:
- the cloud's per-segment values are the means of the joint values at the segment's two ends
  (the free ends zero): the joint values rebuilt from them, T_0 = 0, T_k+1 = 2 t_k - T_k, end
  at T_N = 0 (to 1e-6 of the largest);
- the series' maxTension is the rebuilt joint value of the largest magnitude, signed, and
  maxBendingMoment the largest rebuilt joint moment (relative 1e-6: the cloud has 12
  significant digits, the rebuilding over N segments loses about log10(N) of them);
- with --mu-bar, the series' elastoviscousNumber of every fibre is VALUE within 0.5 %.
With --reference, every cloud value and series column also equals CASE2's to 1e-9 of its
largest (a decomposed run, reconstructed, against the serial one). Prints the figures; exits 1
with a message when a check fails.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_fields import read_list  # noqa: E402

COLUMNS = ["Time", "fiberTime", "endToEnd_x", "endToEnd_y", "endToEnd_z", "lengthError",
           "maxBendAngle", "maxTwistAngle", "substeps", "centre_x", "centre_y", "centre_z",
           "maxTension", "maxBendingMoment", "elastoviscousNumber",
           "S_xx", "S_xy", "S_xz", "S_yy", "S_yz", "S_zz"]
LENGTH = 1.4e-3  # the tutorial's fibre, m


def cloud(case, time):
    d = case / time / "lagrangian" / "fibers"
    ids = [int(x) for x in read_list(d / "fiberId", 1)]
    seg = [int(x) for x in read_list(d / "segmentIndex", 1)]
    tension = read_list(d / "tension", 1)
    moment = read_list(d / "bendingMoment", 1)
    fibres = {}
    for f, s, t, m in zip(ids, seg, tension, moment):
        fibres.setdefault(f, {})[s] = (t, m)
    return {f: [v[s] for s in sorted(v)] for f, v in fibres.items()}


def row(case, fibre, time):
    files = sorted((case / "postProcessing" / "fibers").glob(f"*/fiber{fibre}.dat"))
    if not files:
        sys.exit(f"no postProcessing/fibers/*/fiber{fibre}.dat in {case}")
    lines = [ln for ln in files[0].read_text().splitlines() if ln.strip()]
    header = [ln for ln in lines if ln.startswith("#")][-1].lstrip("#").split()
    if header != COLUMNS:
        sys.exit(f"{files[0]}: columns {header}, expected {COLUMNS}")
    for ln in lines:
        if ln.startswith("#"):
            continue
        v = [float(x) for x in ln.split()]
        if abs(v[0] - float(time)) <= 1e-9 * max(1.0, abs(v[0])):
            return dict(zip(COLUMNS, v))
    sys.exit(f"{files[0]}: no row at time {time}")


def rebuilt(centre_values):
    joints = [0.0]
    for t in centre_values:
        joints.append(2.0 * t - joints[-1])
    return joints


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case", type=pathlib.Path)
    parser.add_argument("time")
    parser.add_argument("--reference", type=pathlib.Path)
    parser.add_argument("--mu-bar", type=float)
    args = parser.parse_args()
    fibres = cloud(args.case, args.time)
    worst = 0.0
    for f, values in sorted(fibres.items()):
        r = row(args.case, f, args.time)
        for k, column in ((0, "maxTension"), (1, "maxBendingMoment")):
            joints = rebuilt([v[k] for v in values])
            peak = max(abs(x) for x in joints)
            if peak == 0.0:
                sys.exit(f"fibre {f}: {column}: every value zero (nothing tested)")
            if abs(joints[-1]) > 1e-6 * peak:
                sys.exit(f"fibre {f}: {column}: rebuilt end value {joints[-1]:.6e} of peak "
                         f"{peak:.6e}: the cloud's values are not centre means of free-ended joints")
            largest = max(joints, key=abs) if k == 0 else max(joints)
            err = abs(largest - r[column]) / peak
            worst = max(worst, err)
            print(f"fibre {f}: {column} {r[column]:.9e}, cloud's largest joint {largest:.9e} "
                  f"(relative {err:.2e})")
            if err > 1e-6:
                sys.exit(f"fibre {f}: series {column} {r[column]:.9e} is not the cloud's "
                         f"largest joint value {largest:.9e}")
        if args.mu_bar is not None:
            mu = r["elastoviscousNumber"]
            print(f"fibre {f}: elastoviscous number {mu:.6g} (expected {args.mu_bar})")
            if abs(mu - args.mu_bar) > 5e-3 * args.mu_bar:
                sys.exit(f"fibre {f}: elastoviscous number {mu} not {args.mu_bar} within 0.5 %")
    if args.reference:
        ref = cloud(args.reference, args.time)
        if sorted(ref) != sorted(fibres):
            sys.exit(f"fibres {sorted(fibres)} against the reference's {sorted(ref)}")
        for f in fibres:
            for k in (0, 1):
                a = [v[k] for v in fibres[f]]
                b = [v[k] for v in ref[f]]
                scale = max(abs(x) for x in b)
                d = max(abs(x - y) for x, y in zip(a, b))
                if d > 1e-9 * scale:
                    sys.exit(f"fibre {f}: cloud field {k} differs from the reference by {d / scale:.2e}")
            ra, rb = row(args.case, f, args.time), row(args.reference, f, args.time)
            for c in COLUMNS[9:]:
                # The centre to 1e-9 of the fibre length (its zero components are round-off)
                floor = LENGTH if c.startswith("centre") else 1e-300
                if abs(ra[c] - rb[c]) > 1e-9 * max(abs(rb[c]), floor):
                    sys.exit(f"fibre {f}: {c} {ra[c]} against the reference's {rb[c]}")
        print("equal to the reference (1e-9)")
    print(f"largest mismatch series/cloud {worst:.2e}")


if __name__ == "__main__":
    main()
