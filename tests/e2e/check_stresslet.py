#!/usr/bin/env python3
"""Checks the fibre stress of a shear-box case: the series' stresslets and fiberStress.

    check_stresslet.py CASE NFIBRES [--reference CASE2]

CASE is the periodic shear box (10 x 10 x 10 cells of 1 mm, cyclic in x and z) with
straight rigid fibres (L = 1.4 mm, d = 7.8 um, slender-body hydrodynamics) in the exact
simple shear u = (gamma y, 0, 0), eta gamma = 4.69 Pa (system/shearBoxParameters), a row
of the time series every step (postProcessing/fibers/0/fiber<k>.dat) and fields (stress)
written at every step. Checks:
- the model's analytic stresslet (rust-core/fiber/tests/stresslet.rs): a rigid fibre along
  p turning with the flow has S = zeta_par L^3/12 (p.E p) p p, zeta_par = 2 pi eta /
  (ln 2r - 0.807), r = L/d. The stresslet of a step is recorded in its last sub-step, which
  starts at the previous row's direction when the step is one sub-step (the series'
  substeps column, checked): each row's S against the analytic S at the previous row's
  end-to-end direction, within TOLERANCE of zeta_par L^3 gamma / 24 (the largest S_xy, at
  45 degrees);
- at every write time, the sum over the cells of fiberStress times the cell volume equals
  the sum of the fibres' stresslets in the rows of that time, to 1e-10 relative (the field
  is written with 12 significant digits);
With --reference: the series' stresslets and fiberStress equal CASE2's (a decomposed run
against the serial one) to 1e-9 of their largest value. Prints the figures; exits 1 with a
message when a check fails.
"""
import argparse
import math
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from check_fields import V, read_list  # noqa: E402

L, D = 1.4e-3, 7.8e-6
# The analytic value at the start of the last sub-step: the chain's small bend (the core's
# test: 2.7e-5) and the segments' inertia (1e-7) remain; the flow's interpolation is exact
# for the linear shear.
TOLERANCE = 1e-4


def parameters(case):
    text = (case / "system" / "shearBoxParameters").read_text()
    get = lambda k: float(re.search(rf"^{k}\s+([-+0-9.eE]+)", text, re.M).group(1))
    return get("shearRate"), get("viscosity")


def read_series(case, nfibres):
    """{fibre: [row dict]} from postProcessing/fibers/0/fiber<k>.dat."""
    series = {}
    for k in range(nfibres):
        path = case / "postProcessing" / "fibers" / "0" / f"fiber{k}.dat"
        header, rows = None, []
        for line in path.read_text().splitlines():
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] == "Time":
                    header = words
                continue
            if line.strip():
                rows.append(dict(zip(header, map(float, line.split()))))
        if header is None or "S_xy" not in header:
            sys.exit(f"{path}: no S_xx ... S_zz columns (header {header})")
        series[k] = rows
    return series


COMPONENTS = ["S_xx", "S_xy", "S_xz", "S_yy", "S_yz", "S_zz"]


def stresslet(row):
    return [row[c] for c in COMPONENTS]


def analytic(p, gamma, eta):
    """zeta_par L^3/12 (p.E p) p p in symmTensor order, E of the shear (gamma y, 0, 0)."""
    zeta_par = 2 * math.pi * eta / (math.log(2 * L / D) - 0.807)
    pep = gamma * p[0] * p[1]
    k = zeta_par * L ** 3 / 12 * pep
    i = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]
    return [k * p[a] * p[b] for a, b in i]


def direction(row):
    e = [row["endToEnd_x"], row["endToEnd_y"], row["endToEnd_z"]]
    n = math.sqrt(sum(x * x for x in e))
    return [x / n for x in e]


def times_with_fields(case):
    out = []
    for d in case.iterdir():
        try:
            t = float(d.name)
        except ValueError:
            continue
        if t > 0 and (d / "fiberStress").is_file():
            out.append((t, d))
    return sorted(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", type=pathlib.Path)
    ap.add_argument("nfibres", type=int)
    ap.add_argument("--reference", type=pathlib.Path)
    a = ap.parse_args()
    gamma, eta = parameters(a.case)
    series = read_series(a.case, a.nfibres)
    zeta_par = 2 * math.pi * eta / (math.log(2 * L / D) - 0.807)
    scale = zeta_par * L ** 3 * gamma / 24
    worst, compared = 0.0, 0
    for k, rows in series.items():
        for prev, row in zip(rows, rows[1:]):
            if row["substeps"] != 1:
                sys.exit(f"fibre {k} at t = {row['Time']}: {row['substeps']} sub-steps; the "
                         "check needs steps of one sub-step (a shorter deltaT)")
            want = analytic(direction(prev), gamma, eta)
            got = stresslet(row)
            err = max(abs(g - w) for g, w in zip(got, want)) / scale
            worst = max(worst, err)
            compared += 1
            if err > TOLERANCE:
                sys.exit(f"fibre {k} at t = {row['Time']}: S {got} against the analytic {want}: "
                         f"{err:.2e} of zeta_par L^3 gamma/24 = {scale:.4e} N m (> {TOLERANCE})")
    print(f"series: {compared} rows of {a.nfibres} fibres = zeta_par L^3/12 (p.E p) pp within "
          f"{worst:.2e} of zeta_par L^3 gamma/24 = {scale:.4e} N m (tolerance {TOLERANCE})")

    fields = times_with_fields(a.case)
    if not fields:
        sys.exit(f"{a.case}: no time folder with fiberStress")
    worst_sum = 0.0
    for t, d in fields:
        values = read_list(d / "fiberStress", 6)
        total = [sum(v[c] for v in values) * V for c in range(6)]
        rows = [r for rs in series.values() for r in rs if abs(r["Time"] - t) <= 1e-9 * t]
        if len(rows) != a.nfibres:
            sys.exit(f"t = {t}: {len(rows)} series rows for {a.nfibres} fibres")
        want = [sum(stresslet(r)[c] for r in rows) for c in range(6)]
        big = max(abs(x) for x in want)
        err = max(abs(g - w) for g, w in zip(total, want)) / big
        worst_sum = max(worst_sum, err)
        if err > 1e-10:
            sys.exit(f"t = {t}: sum of fiberStress V = {total}, sum of the stresslets {want}: "
                     f"{err:.2e} relative (> 1e-10)")
    print(f"fiberStress: at {len(fields)} write times sum(fiberStress V) = sum of the series' "
          f"stresslets within {worst_sum:.2e} relative (tolerance 1e-10)")

    if a.reference:
        ref = read_series(a.reference, a.nfibres)
        big = max(abs(x) for rs in ref.values() for r in rs for x in stresslet(r))
        err = 0.0
        for k in ref:
            if len(ref[k]) != len(series[k]):
                sys.exit(f"fibre {k}: {len(series[k])} rows, the reference {len(ref[k])}")
            for r, s in zip(ref[k], series[k]):
                err = max(err, max(abs(x - y) for x, y in zip(stresslet(r), stresslet(s))))
        if err > 1e-9 * big:
            sys.exit(f"series stresslets differ from the reference by {err / big:.2e} of the "
                     "largest (> 1e-9)")
        ferr = 0.0
        for t, d in fields:
            mine = read_list(d / "fiberStress", 6)
            theirs = read_list(a.reference / d.name / "fiberStress", 6)
            fbig = max(abs(x) for v in theirs for x in v)
            ferr = max(ferr, max(abs(x - y) for u, v in zip(mine, theirs)
                                 for x, y in zip(u, v)) / fbig)
        if ferr > 1e-9:
            sys.exit(f"fiberStress differs from the reference by {ferr:.2e} of its largest "
                     "(> 1e-9)")
        print(f"against the reference: series stresslets within {err / big:.2e}, fiberStress "
              f"within {ferr:.2e} of the largest (tolerance 1e-9)")


if __name__ == "__main__":
    main()
