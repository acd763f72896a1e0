#!/usr/bin/env python3
"""The orientation field of straight rigid fibres in simple shear against Jeffery's orbits.

    check_jeffery.py CASE SHEAR_RATE TOLERANCE [--coarser CASE2] [--sigmas 4]

CASE is a shear box of check_fields.py (U = (SHEAR_RATE y, 0, 0)) run from t = 0 with
writeAtStart yes and fields (volumeFraction orientation): straight rigid fibres of one length
and one diameter, hydrodynamics slenderBody (the default). Checks:

1. t = 0: the fibres' initial directions, drawn uniformly at random (generate, directions
   random), give the domain-averaged orientation tensor I/3 within SIGMAS standard errors of
   the mean of p_i p_j over n independent uniform directions, n the number of fibres (the
   segments of a straight fibre share its direction): Var(p_x^2) = 1/5 - 1/9 = 4/45 and
   Var(p_x p_y) = E(p_x^2 p_y^2) = 1/15, so |<a2_ii> - 1/3| <= SIGMAS sqrt(4/45/n) and
   |<a2_ij>| <= SIGMAS sqrt(1/15/n).
2. At every later time folder: the domain-averaged a2 of the fields (the cells' a2 weighted
   by their segment length, here the volume fraction: one diameter) equals the mean over the
   fibres of p p on the exact Jeffery orbit of each fibre's initial direction (read from the
   cloud of t = 0, so that the reference has no sampling error), every component to
   TOLERANCE. Jeffery's orbit for the velocity gradient A (A_xy = SHEAR_RATE) is
   p = q/|q| with dq/dt = (W + lambda E) q, W and E the rotation and strain rate parts of A;
   lambda = (r_e^2 - 1)/(r_e^2 + 1) with r_e = 1.24 r/sqrt(ln r), r = L/d: Cox's
   equivalent aspect ratio of the whole fibre, the one the model's slenderBody resistance
   gives a straight rigid chain for any number of segments
   (rust-core/fiber/src/drag_slender_body.rs): nothing is fitted. In the (x, y) plane the
   solution is exact: q(t) = cos(w t) q0 + sin(w t)/w (W + lambda E) q0,
   w = SHEAR_RATE sqrt(1 - lambda^2)/2, q_z constant.

3. With --coarser CASE2, the same fibres run with twice the time step: what separates the
   model from Jeffery's orbits is then its time-step error alone when the root mean square
   deviation (over the times and components) falls by at least 3 from CASE2 to CASE (4 for a
   second-order integrator, timeIntegration extrapolated; 2 for first order; about 1 for a
   wrong effective aspect ratio, whose deviation does not fall with the step).

Also prints, not checked, the deviation from Jeffery's orbits for the fibres' own aspect
ratio r instead of r_e and for a 1 % larger r_e (what a wrong effective aspect ratio looks
like) and how far a2 moved from its initial value. Exits 1 with a message when a check fails.
"""
import argparse
import math
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_fields  # noqa: E402

COMPONENTS = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]


def domain_a2(case, time):
    d = pathlib.Path(case, time)
    phi = check_fields.read_list(d / "fiberVolumeFraction", 1)
    a2 = check_fields.read_list(d / "fiberOrientation", 6)
    total = sum(phi)
    return [sum(w * t[c] for w, t in zip(phi, a2)) / total for c in range(6)]


def initial_fibres(case):
    """Per fibre: its direction at t = 0, its length and diameter."""
    d = pathlib.Path(case, "0", "lagrangian", "fibers")
    ids = [int(x) for x in check_fields.read_list(d / "fiberId", 1)]
    frame = check_fields.read_list(d / "orientation", 9)
    length = check_fields.read_list(d / "length", 1)
    diameter = check_fields.read_list(d / "diameter", 1)
    fibres = {}
    for i, r, l, dia in zip(ids, frame, length, diameter):
        f = fibres.setdefault(i, {"p": (r[2], r[5], r[8]), "L": 0.0, "d": dia})
        f["L"] += l
    return fibres


def jeffery_a2(directions, shear, lam, t):
    b_xy = shear * (1 + lam) / 2
    b_yx = -shear * (1 - lam) / 2
    w = shear * math.sqrt(1 - lam * lam) / 2
    c, s = math.cos(w * t), math.sin(w * t) / w
    a2 = [0.0] * 6
    for px, py, pz in directions:
        qx = c * px + s * b_xy * py
        qy = c * py + s * b_yx * px
        q = (qx, qy, pz)
        n2 = qx * qx + qy * qy + pz * pz
        for k, (i, j) in enumerate(COMPONENTS):
            a2[k] += q[i] * q[j] / n2
    return [x / len(directions) for x in a2]


def deviation(case, directions, shear, lam, a0):
    """The field's a2 against the Jeffery orbits of shape factor lam at every time folder
    after 0: the largest and root mean square deviation, where, how far a2 moved from a0,
    the last a2 and the times."""
    times = sorted((q.name for q in pathlib.Path(case).iterdir()
                    if q.is_dir() and re.fullmatch(r"[0-9.eE+-]+", q.name) and float(q.name) > 0
                    and (q / "fiberOrientation").exists()), key=float)
    if not times:
        sys.exit(f"no time folders with fiberOrientation after 0 in {case}")
    worst, worst_t, squares, moved = 0.0, None, 0.0, 0.0
    for t in times:
        a2 = domain_a2(case, t)
        ref = jeffery_a2(directions, shear, lam, float(t))
        dev = [abs(x - y) for x, y in zip(a2, ref)]
        if max(dev) > worst:
            worst, worst_t = max(dev), t
        squares += sum(d * d for d in dev)
        moved = max(moved, max(abs(x - y) for x, y in zip(a2, a0)))
    rms = math.sqrt(squares / (6 * len(times)))
    return worst, worst_t, rms, moved, a2, times


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case")
    p.add_argument("shear_rate", type=float)
    p.add_argument("tolerance", type=float)
    p.add_argument("--coarser", help="the same case run with twice the time step")
    p.add_argument("--sigmas", type=float, default=4)
    a = p.parse_args()

    fibres = initial_fibres(a.case)
    n = len(fibres)
    lengths = {round(f["L"], 15) for f in fibres.values()}
    diameters = {f["d"] for f in fibres.values()}
    if len(lengths) != 1 or len(diameters) != 1:
        sys.exit(f"the fibres must share one length and one diameter: {lengths}, {diameters}")
    r = lengths.pop() / diameters.pop()
    r_e = 1.24 * r / math.sqrt(math.log(r))
    lam_e = (r_e * r_e - 1) / (r_e * r_e + 1)
    lam_r = (r * r - 1) / (r * r + 1)
    period = 2 * math.pi * (r_e + 1 / r_e) / a.shear_rate
    directions = [f["p"] for f in fibres.values()]
    fails = []

    # 1. t = 0: I/3
    a0 = domain_a2(a.case, "0")
    sd_diag = a.sigmas * math.sqrt(4 / 45 / n)
    sd_off = a.sigmas * math.sqrt(1 / 15 / n)
    diag = max(abs(a0[k] - 1 / 3) for k in (0, 3, 5))
    off = max(abs(a0[k]) for k in (1, 2, 4))
    if diag > sd_diag or off > sd_off:
        fails.append(f"t = 0: a2 = {a0} is not I/3: diagonal off by {diag:.4f} ({a.sigmas:g} sigma"
                     f" {sd_diag:.4f}), off-diagonal {off:.4f} ({a.sigmas:g} sigma {sd_off:.4f})")
    figures = [f"{n} fibres, r = {r:.4g}, r_e = {r_e:.4g}, Jeffery period {period:.4g} s",
               f"t = 0: a2 diagonal off 1/3 by {diag:.4f} ({a.sigmas:g} sigma {sd_diag:.4f}),"
               f" off-diagonal {off:.4f} ({a.sigmas:g} sigma {sd_off:.4f})"]

    # 2. later times: Jeffery's orbits
    worst, worst_t, rms, moved, last, times = deviation(a.case, directions, a.shear_rate, lam_e, a0)
    wrong_r = deviation(a.case, directions, a.shear_rate, lam_r, a0)[0]
    r_e1 = 1.01 * r_e
    wrong_e = deviation(a.case, directions, a.shear_rate, (r_e1 ** 2 - 1) / (r_e1 ** 2 + 1), a0)[0]
    figures.append(f"{len(times)} times to t = {times[-1]} s ({float(times[-1]) / period:.2f} periods):"
                   f" largest |a2 - a2_Jeffery(r_e)| = {worst:.2e} (at t = {worst_t}; tolerance"
                   f" {a.tolerance:g}), root mean square {rms:.2e}; a2 moved up to {moved:.3f} from"
                   f" t = 0, to a2_xx {last[0]:.4f}, a2_xy {last[1]:.4f}, a2_yy {last[3]:.4f} at the"
                   f" end; not checked: with the fibres' own r = {r:.4g} instead of r_e {wrong_r:.2e},"
                   f" with 1.01 r_e {wrong_e:.2e}")
    if worst > a.tolerance:
        fails.append(f"a2 departs from the average of the Jeffery orbits by {worst:.3e} at t = {worst_t}"
                     f" (tolerance {a.tolerance:g})")

    # 3. the time-step error
    if a.coarser:
        if initial_fibres(a.coarser) != fibres:
            sys.exit(f"{a.coarser} does not start from the fibres of {a.case}")
        c_worst, _, c_rms, _, _, c_times = deviation(a.coarser, directions, a.shear_rate, lam_e, a0)
        if c_times != times:
            sys.exit(f"{a.coarser} has other time folders than {a.case}")
        ratio = c_rms / rms if rms > 0 else math.inf
        figures.append(f"at twice the step: largest {c_worst:.2e}, root mean square {c_rms:.2e},"
                       f" {ratio:.2f} times this run's (second order: 4)")
        if ratio < 3:
            fails.append(f"the deviation from Jeffery's orbits falls by {ratio:.2f} only when the step is"
                         f" halved (root mean square {c_rms:.3e} to {rms:.3e}; at least 3 expected)")
    if fails:
        sys.exit("; ".join(fails + figures))
    print("; ".join(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
