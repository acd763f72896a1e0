#!/usr/bin/env python3
"""Validation of the shear-box case 'periodic': prints PASS/FAIL with the numbers.

    validation/validate.py [--case DIR]

Reads the cloud the function object wrote at the start time and at the last
time folder (<time>/lagrangian/fibers/, ../../tools/lagrangianCloud.py) and the
time series (postProcessing/fibers/0/fibers.dat), and checks:

1. Every fibre is still there: the last cloud holds every fibre of the start
   time with all its segments, and no fibre was removed (escaped.dat).
   No fibre can reach a wall (system/fiberCloud), so a fibre missing has been
   lost at a cyclic patch.
2. The particles lie in the mesh: each position (the segment centre's image)
   inside the box to 1e-9 m, and unwrappedCentre - position a whole number of
   periods, (2 h, 0, 0) in x and (0, 0, 2 h) in z (h = halfHeight): off a whole
   number by at most 1e-9 of a period, nothing left over beyond 1e-10 m (the
   cloud is written with 12 digits: about 1e-13 m here).
3. The fibres are whole: consecutive unwrapped segment centres of every fibre
   are one segment length l apart, | |c_i+1 - c_i| / l - 1 | <= 1e-6 (a rigid
   fibre, its joints bent by the flow by 1e-5 to 1e-4 rad: measured 7e-10 in
   -test, 7e-9 in the full run; a fibre cut at a cyclic patch would jump by a period, 70 l).
4. Fibres crossed the cyclic patches: the number of fibres whose segments lie
   one or more periods from their image (at least one, or the check says
   nothing) and the most periods any travelled, and the fibres straddling a
   cyclic patch at the last time (their images lie on both sides of the box).
5. The length error (the joint gaps over the fibre length) of every fibre at
   every row of the time series stays below 1e-10 (the rigid fibre of
   shearBox/rigid: 3e-16): crossing a cyclic patch changes nothing of the fibre.
Exit code 0 when every check passes.
"""

import argparse
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import fiberSeries  # noqa: E402
import lagrangianCloud  # noqa: E402
from foamCase import fail, foam_value  # noqa: E402

INSIDE_TOLERANCE = 1e-9         # m, see above
PERIOD_TOLERANCE = 1e-9         # of a period
LEFT_OVER_TOLERANCE = 1e-10     # m
SPACING_TOLERANCE = 1e-6        # of a segment length
LENGTH_ERROR_TOLERANCE = 1e-10


def times_with_cloud(case):
    out = []
    for n in os.listdir(case):
        if re.fullmatch(r"[0-9.eE+-]+", n) and os.path.isdir(os.path.join(case, n, "lagrangian", "fibers")):
            out.append((float(n), n))
    return [n for _, n in sorted(out)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", default=os.path.join(HERE, ".."))
    args = parser.parse_args()
    case = os.path.abspath(args.case)

    h = float(foam_value(case, "system/shearBoxParameters", "halfHeight"))
    period = 2 * h
    translations = [(period, 0.0, 0.0), (0.0, 0.0, period)]
    length = float(foam_value(case, "system/controlDict", "functions/fibers/fiberProperties/length"))
    segments = int(foam_value(case, "system/controlDict", "functions/fibers/fiberProperties/segments"))
    spacing = length / segments

    times = times_with_cloud(case)
    if len(times) < 2:
        fail(f"need the cloud at the start and at a later time, found {times}")
    try:
        start = lagrangianCloud.read_cloud(case, times[0])
        last = lagrangianCloud.read_cloud(case, times[-1])
    except lagrangianCloud.CloudError as e:
        fail(str(e))
    failures = 0

    def verdict(ok, text):
        nonlocal failures
        print(("PASS: " if ok else "FAIL: ") + text)
        failures += 0 if ok else 1

    # 1. Every fibre still there
    removed = os.path.join(case, "postProcessing", "fibers", "0", "escaped.dat")
    missing = sorted(set(start) - set(last))
    short = sorted(f for f in last if len(last[f]) != len(start.get(f, [])))
    verdict(not missing and not short and not os.path.exists(removed),
            f"every fibre present: {len(last)} of {len(start)} fibres at t = {times[-1]} with"
            f" {sum(len(s) for s in last.values())} segments ({segments} each)"
            + (f"; missing {missing[:10]}" if missing else "")
            + (f"; with other segment counts {short[:10]}" if short else "")
            + ("; escaped.dat exists" if os.path.exists(removed) else ""))

    # 2. Particles in the mesh, at whole periods from the unwrapped centres
    outside = 0
    worst_period = 0.0
    worst_left = 0.0
    crossed = {}
    straddling = 0
    for f, segs in last.items():
        most = 0
        sides = set()
        for s in segs:
            p = s["position"]
            if any(abs(c) > h + INSIDE_TOLERANCE for c in p):
                outside += 1
            ns, off, left = lagrangianCloud.periods(s["unwrapped"], p, translations)
            worst_period = max(worst_period, off)
            worst_left = max(worst_left, left)
            most = max([most] + [abs(n) for n in ns])
            sides.add(tuple(ns))
        if most > 0:
            crossed[f] = most
        if len(sides) > 1:
            straddling += 1
    n_particles = sum(len(s) for s in last.values())
    verdict(outside == 0 and worst_period <= PERIOD_TOLERANCE and worst_left <= LEFT_OVER_TOLERANCE,
            f"particles in the mesh: {n_particles - outside} of {n_particles} inside the box"
            f" (|x|, |y|, |z| <= {h:g} m); unwrappedCentre - position off whole periods by at most"
            f" {worst_period:.1e} of a period (tolerance {PERIOD_TOLERANCE:g}), left over"
            f" {worst_left:.1e} m (tolerance {LEFT_OVER_TOLERANCE:g} m)")

    # 3. Whole fibres
    worst_spacing = 0.0
    for segs in last.values():
        for a, b in zip(segs, segs[1:]):
            d = math.dist(a["unwrapped"], b["unwrapped"])
            worst_spacing = max(worst_spacing, abs(d / spacing - 1))
    verdict(worst_spacing <= SPACING_TOLERANCE,
            f"fibres whole: consecutive unwrapped segment centres one segment length apart to"
            f" {worst_spacing:.1e} (tolerance {SPACING_TOLERANCE:g})")

    # 4. Crossings
    verdict(len(crossed) > 0,
            f"cyclic patches crossed: {len(crossed)} of {len(last)} fibres are one or more periods"
            f" from their images at t = {times[-1]} (most: {max(crossed.values(), default=0)}"
            f" periods); {straddling} fibres straddle a cyclic patch now")

    # 5. Length errors
    try:
        _, series = fiberSeries.coupled_series(case)
    except fiberSeries.SeriesError as e:
        fail(str(e))
    rows = [r for rs in series.values() for r in rs]
    worst_length = max(r["length_error"] for r in rows)
    verdict(worst_length <= LENGTH_ERROR_TOLERANCE and len(series) == len(start),
            f"length error: largest {worst_length:.2e} over {len(rows)} rows of {len(series)} fibres"
            f" (tolerance {LENGTH_ERROR_TOLERANCE:g})")

    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
