#!/usr/bin/env python3
"""Checks the fibre fields of a shear-box case against the cloud written with them.

    check_fields.py CASE TIME NFIBRES [--reference CASE2]

CASE is the 10 x 10 x 10 box of 0.01 m centred at the origin (cells numbered x fastest),
cyclic in x and z. Reads CASE/TIME/fiber{NumberDensity,VolumeFraction,Orientation,Velocity}
and the cloud CASE/TIME/lagrangian/fibers (ASCII), deposits every segment of the cloud in
the cell of its centre's periodic image, and checks:
- each field equals the deposit cell by cell (1e-10 of the field's largest value: both
  are read from files written with 12 significant digits): the
  number of fibres (1/N per segment of a fibre of N), the segments' volume pi/4 d^2 l, the
  length-weighted mean of p p (p the segment axis, the orientation's third column) and of
  the velocity;
- the number density integrates to NFIBRES (relative 1e-12);
- the length-weighted mean orientation over the mesh is I/3 within 4 standard errors of
  NFIBRES directions drawn uniformly at random (|a2_ii - 1/3| <= 4 sqrt(4/45/N),
  |a2_ij| <= 4 sqrt(1/15/N)): true of the tutorial's straight fibres in random directions.
With --reference, every field also equals CASE2's to 1e-10 of its largest value (a
decomposed run, reconstructed, against the serial one). Prints the figures; exits 1 with
a message when a check fails.
"""
import argparse
import math
import pathlib
import re
import sys

N, SIDE = 10, 0.01
H = SIDE / N
V = H ** 3


def read_list(path, width):
    """An OpenFOAM ASCII list (IOField or a field's internalField), as floats or tuples."""
    text = path.read_text()
    m = re.search(r"internalField\s+(uniform|nonuniform)", text)
    if m:
        text = text[m.end():]
        if m.group(1) == "uniform":
            vals = [float(x) for x in re.findall(r"[-+0-9.eE]+", text.split(";")[0])]
            one = vals if width > 1 else vals[0]
            return [one] * N ** 3
        text = text[re.search(r"List<\w+>", text).end():]
    else:
        text = text[text.index("\n", text.index("}") if "FoamFile" in text else 0):]
    m = re.search(r"(\d+)\s*([({])", text)
    n = int(m.group(1))
    if m.group(2) == "{":
        inner = text[m.end():text.index("}", m.end())]
        vals = [float(x) for x in inner.replace("(", " ").replace(")", " ").split()]
        return [vals if width > 1 else vals[0]] * n
    body = text[m.end():]
    if width == 1:
        vals = [float(x) for x in body.split(")")[0].split()]
    else:
        vals = [[float(x) for x in t.split()] for t in re.findall(r"\(([^()]*)\)", body)[:n]]
    if len(vals) != n:
        sys.exit(f"{path}: {len(vals)} values for {n}")
    return vals


def fields(case, time):
    d = pathlib.Path(case, time)
    return {
        "n": read_list(d / "fiberNumberDensity", 1),
        "phi": read_list(d / "fiberVolumeFraction", 1),
        "a2": read_list(d / "fiberOrientation", 6),
        "u": read_list(d / "fiberVelocity", 3),
    }


def deposit(case, time, segments_per_fibre):
    d = pathlib.Path(case, time, "lagrangian", "fibers")
    centres = read_list(d / "unwrappedCentre", 3)
    velocity = read_list(d / "velocity", 3)
    frame = read_list(d / "orientation", 9)
    length = read_list(d / "length", 1)
    diameter = read_list(d / "diameter", 1)
    n = [0.0] * N ** 3
    phi = [0.0] * N ** 3
    ll = [0.0] * N ** 3
    pp = [[0.0] * 6 for _ in range(N ** 3)]
    lu = [[0.0] * 3 for _ in range(N ** 3)]
    for c, u, r, l, dia in zip(centres, velocity, frame, length, diameter):
        x = (c[0] + SIDE / 2) % SIDE
        z = (c[2] + SIDE / 2) % SIDE
        y = c[1] + SIDE / 2
        i, j, k = int(x / H), int(y / H), int(z / H)
        cell = i + N * (j + N * k)
        n[cell] += 1 / segments_per_fibre
        phi[cell] += math.pi / 4 * dia * dia * l
        ll[cell] += l
        p = (r[2], r[5], r[8])
        for q, (a, b) in enumerate([(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]):
            pp[cell][q] += l * p[a] * p[b]
        for q in range(3):
            lu[cell][q] += l * u[q]
    a2 = [[v / ll[c] for v in pp[c]] if ll[c] > 0 else [0.0] * 6 for c in range(N ** 3)]
    um = [[v / ll[c] for v in lu[c]] if ll[c] > 0 else [0.0] * 3 for c in range(N ** 3)]
    return {"n": [x / V for x in n], "phi": [x / V for x in phi], "a2": a2, "u": um}, len(centres)


def flat(values):
    return [x for v in values for x in (v if isinstance(v, list) else [v])]


def largest_difference(a, b):
    worst = 0.0
    for key in a:
        fa, fb = flat(a[key]), flat(b[key])
        scale = max(abs(x) for x in fb) or 1.0
        worst = max(worst, max(abs(x - y) for x, y in zip(fa, fb)) / scale)
    return worst


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case")
    p.add_argument("time")
    p.add_argument("nfibres", type=int)
    p.add_argument("--segments", type=int, default=10)
    p.add_argument("--reference")
    a = p.parse_args()
    f = fields(a.case, a.time)
    expected, nseg = deposit(a.case, a.time, a.segments)
    fails = []
    dep_err = largest_difference(f, expected)
    if dep_err > 1e-10:
        fails.append(f"the fields differ from the cloud's deposit by {dep_err:.3e} of their largest values")
    count = sum(f["n"]) * V
    if abs(count - a.nfibres) > 1e-12 * a.nfibres:
        fails.append(f"number density integrates to {count!r}, not {a.nfibres}")
    mean = [0.0] * 6
    for phi, t in zip(f["phi"], f["a2"]):
        for c in range(6):
            mean[c] += phi * t[c]
    total = sum(f["phi"])
    mean = [m / total for m in mean]
    sd_diag = 4 * math.sqrt(4 / 45 / a.nfibres)
    sd_off = 4 * math.sqrt(1 / 15 / a.nfibres)
    diag_err = max(abs(mean[c] - 1 / 3) for c in (0, 3, 5))
    off_err = max(abs(mean[c]) for c in (1, 2, 4))
    if diag_err > sd_diag or off_err > sd_off:
        fails.append(f"mean orientation {mean} is not I/3: diagonal off by {diag_err:.4f} (4 sigma"
                     f" {sd_diag:.4f}), off-diagonal {off_err:.4f} (4 sigma {sd_off:.4f})")
    ref_err = None
    if a.reference:
        ref_err = largest_difference(f, fields(a.reference, a.time))
        if ref_err > 1e-10:
            fails.append(f"fields differ from {a.reference} by {ref_err:.3e} of their largest values")
    if fails:
        sys.exit("; ".join(fails))
    print(f"{nseg} segments; fields vs deposit {dep_err:.1e}; count {count:.12g}; mean a2 diagonal off"
          f" 1/3 by {diag_err:.4f} (4 sigma {sd_diag:.4f}), off-diagonal {off_err:.4f}"
          f" (4 sigma {sd_off:.4f})" + (f"; vs serial {ref_err:.1e}" if ref_err is not None else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
