#!/usr/bin/env python3
"""Checks the time-averaged fibre fields (fieldAverage) of a shear-box case.

    check_fields_average.py CASE TIME (--constant | --series START | --reference CASE2)
                            [--means CASE3] [--nfibres N] [--segments N]

CASE is a shear box of check_fields.py (10 x 10 x 10 cells of 1 mm, x fastest, cyclic in x
and z), run with fields (numberDensity volumeFraction orientation velocity) and a
fieldAverage of all four. The Means read are those of CASE/TIME (or of CASE3/TIME with
--means): fiber{NumberDensity,VolumeFraction,Orientation,Velocity,LengthDensity}Mean, and
the averaging state TIME/uniform/lagrangian/fibers/fieldAverageProperties.

--constant    a run whose instantaneous fields do not change: each Mean equals the
              instantaneous field of TIME (and fiberLengthDensityMean the segment length per
              cell volume of the cloud of TIME), cell by cell;
--series S    a run written at every step: each Mean equals the average, computed here,
              of the fields written at the steps that end at or after S (to half a step)
              up to TIME, each weighted by its step (the difference to the time folder
              before it): numberDensity and volumeFraction the plain time means, orientation
              and velocity weighted by the segment length in the cell at each step (from
              the cloud written with the fields: sum dt l a2 / sum dt l); the state's
              totalIter and totalTime are those steps and their time;
--reference C each Mean equals that of the case C at TIME (a restart against the run it
              continues, a decomposed run reconstructed against the serial one).

Every comparison is to 1e-10 of the largest value of the field (the fields are written with
12 significant digits). With --nfibres the number density Mean integrates to N (the fibres
stay in the periodic box: relative 1e-12). Prints the figures; exits 1 with a message when a
check fails.
"""
import argparse
import math
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_fields  # noqa: E402

V = check_fields.V
KEYS = {"n": ("NumberDensity", 1), "phi": ("VolumeFraction", 1), "a2": ("Orientation", 6),
        "u": ("Velocity", 3), "len": ("LengthDensity", 1)}
TOL = 1e-10


def means(case, time):
    d = pathlib.Path(case, time)
    return {k: check_fields.read_list(d / f"fiber{name}Mean", w) for k, (name, w) in KEYS.items()}


def state(case, time):
    text = pathlib.Path(case, time, "uniform/lagrangian/fibers/fieldAverageProperties").read_text()
    it = int(re.search(r"totalIter\s+(\d+);", text).group(1))
    tt = float(re.search(r"totalTime\s+([-+0-9.eE]+);", text).group(1))
    return it, tt


def instantaneous(case, time, segments):
    """The fields written at TIME and the segment length per cell volume of its cloud."""
    f = check_fields.fields(case, time)
    d = pathlib.Path(case, time, "lagrangian", "fibers")
    centres = check_fields.read_list(d / "unwrappedCentre", 3)
    length = check_fields.read_list(d / "length", 1)
    n = check_fields.N
    ll = [0.0] * n ** 3
    for c, l in zip(centres, length):
        x = (c[0] + check_fields.SIDE / 2) % check_fields.SIDE
        z = (c[2] + check_fields.SIDE / 2) % check_fields.SIDE
        y = c[1] + check_fields.SIDE / 2
        i, j, k = int(x / check_fields.H), int(y / check_fields.H), int(z / check_fields.H)
        ll[i + n * (j + n * k)] += l
    f["len"] = [x / V for x in ll]
    return f


def difference(a, b):
    """Largest difference per field over its largest value, and the worst field."""
    worst, which = 0.0, None
    for key in KEYS:
        fa, fb = check_fields.flat(a[key]), check_fields.flat(b[key])
        if len(fa) != len(fb):
            sys.exit(f"{key}: {len(fa)} values against {len(fb)}")
        scale = max(abs(x) for x in fb) or 1.0
        d = max(abs(x - y) for x, y in zip(fa, fb)) / scale
        if d >= worst:
            worst, which = d, key
    return worst, which


def series_average(case, time, start, segments):
    """The average of the fields written at every step from START to TIME."""
    names = [p.name for p in pathlib.Path(case).iterdir()
             if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)]
    times = sorted(names, key=float)
    t_end = float(time)
    ncell = check_fields.N ** 3
    sums = {"n": [0.0] * ncell, "phi": [0.0] * ncell, "len": [0.0] * ncell,
            "a2": [[0.0] * 6 for _ in range(ncell)], "u": [[0.0] * 3 for _ in range(ncell)]}
    total, steps = 0.0, 0
    for prev, t in zip(times, times[1:]):
        dt = float(t) - float(prev)
        if float(t) < start - 0.5 * dt or float(t) > t_end + 0.5 * dt:
            continue
        f = instantaneous(case, t, segments)
        total += dt
        steps += 1
        for c in range(ncell):
            sums["n"][c] += dt * f["n"][c]
            sums["phi"][c] += dt * f["phi"][c]
            w = dt * f["len"][c]
            sums["len"][c] += w
            for q in range(6):
                sums["a2"][c][q] += w * f["a2"][c][q]
            for q in range(3):
                sums["u"][c][q] += w * f["u"][c][q]
    if steps == 0:
        sys.exit(f"no time folders of {case} from {start} to {time}")
    out = {"n": [x / total for x in sums["n"]], "phi": [x / total for x in sums["phi"]],
           "len": [x / total for x in sums["len"]]}
    out["a2"] = [[v / sums["len"][c] for v in sums["a2"][c]] if sums["len"][c] > 0 else [0.0] * 6
                 for c in range(ncell)]
    out["u"] = [[v / sums["len"][c] for v in sums["u"][c]] if sums["len"][c] > 0 else [0.0] * 3
                for c in range(ncell)]
    return out, steps, total


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case")
    p.add_argument("time")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--constant", action="store_true")
    g.add_argument("--series", type=float, metavar="START")
    g.add_argument("--reference")
    p.add_argument("--means", help="read the Means from this case instead")
    p.add_argument("--nfibres", type=int)
    p.add_argument("--segments", type=int, default=10)
    a = p.parse_args()
    mcase = a.means or a.case
    m = means(mcase, a.time)
    it, tt = state(mcase, a.time)
    fails, figures = [], [f"{it} steps averaged over {tt:.6g} s"]
    if a.constant:
        err, key = difference(m, instantaneous(a.case, a.time, a.segments))
        figures.append(f"Means vs the instantaneous fields {err:.1e} (largest: {key})")
        if err > TOL:
            fails.append(f"the Means differ from the instantaneous fields by {err:.3e} ({key})")
    elif a.series is not None:
        expected, steps, total = series_average(a.case, a.time, a.series, a.segments)
        err, key = difference(m, expected)
        figures.append(f"Means vs the average of the {steps} steps written from {a.series:g}"
                       f" {err:.1e} (largest: {key})")
        if err > TOL:
            fails.append(f"the Means differ from the average of the written steps by {err:.3e} ({key})")
        if it != steps or abs(tt - total) > 1e-9 * total:
            fails.append(f"the state says {it} steps over {tt!r} s; the folders give {steps} over {total!r}")
    else:
        err, key = difference(m, means(a.reference, a.time))
        figures.append(f"Means vs {pathlib.Path(a.reference).name}'s {err:.1e} (largest: {key})")
        if err > TOL:
            fails.append(f"the Means differ from {a.reference}'s by {err:.3e} ({key})")
        rit, rtt = state(a.reference, a.time)
        if rit != it or abs(rtt - tt) > 1e-12 * max(tt, 1e-300):
            fails.append(f"the state says {it} steps over {tt!r} s; {a.reference}: {rit} over {rtt!r}")
    if a.nfibres:
        count = sum(m["n"]) * V
        figures.append(f"count {count:.12g}")
        if abs(count - a.nfibres) > 1e-12 * a.nfibres:
            fails.append(f"fiberNumberDensityMean integrates to {count!r}, not {a.nfibres}")
    trace = [t[0] + t[3] + t[5] for t in m["a2"]]
    visited = [tr for tr, w in zip(trace, m["len"]) if w > 0]
    off = max(abs(tr - 1) for tr in visited) if visited else math.inf
    figures.append(f"trace of fiberOrientationMean 1 to {off:.1e} in the {len(visited)} cells visited")
    if off > 1e-9:
        fails.append(f"fiberOrientationMean has a trace off 1 by {off:.3e} where fibres were")
    if fails:
        sys.exit("; ".join(fails))
    print("; ".join(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
