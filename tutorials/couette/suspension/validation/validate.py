"""The Couette suspension's momentum balance and relative viscosity.

    python3 validation/validate.py [CASE]

In a steady plane Couette flow with force-free particles the mean of the two walls' shear
stress exceeds the fibre-free mu 2U/H by the volume average of the particle stress,
sum_f S_xy,f / V (integrate d tau/dy + f_x = 0 across the gap twice). Reads the walls' stress
(postProcessing/bottomStress, topStress: wallShearStress averaged over each wall, every step)
and the fibres' stresslets (postProcessing/fibers/0/fiber*.dat, column S_xy), averages both
over t >= 0.1 s (after the start-up: H^2/nu = 0.04 s), and fails unless they agree within 1 %
and the 200 fibres raise the wall stress by at least 1 % of mu 2U/H.
Prints the suspension's relative viscosity, the wall stress over mu 2U/H, and compares it with
dilute slender-body theory (validation/dilute_theory.py): over the same window, the fibres on
their Jeffery orbits in the undisturbed shear from their directions at its start, with
Batchelor's leading-order stresslet and with the model's; and the long-time value, averaged over
whole orbits from an isotropic start; also with Batchelor's cylinder stresslet to higher order.
Two-way, the mesh carries each fibre's non-local interaction with itself, which the model's
one-way stresslet (the translation's drag constant applied to the stretching) leaves out: an
isolated fibre's two-way stresslet lies between the model's and Batchelor's cylinder's
(docs/two-way.md), so the check asks the measured viscosity increase to be at least the dilute
one with the model's stresslet (less 1 %). Counting the fibres' own disturbance twice
(selfInteraction uncorrected) puts it below. These fibres are not dilute (n L^3 = 12.5, the
walls 0.6 L from the fibres' band). Writes validation/output/balance.txt.
"""
import glob
import math
import os
import sys

from dilute_theory import Orbits

MU, U, H, V, START = 1000 * 1e-4, 0.01, 0.002, 0.004 * 0.002 * 0.002, 0.1
LENGTH, DIAMETER = 1e-3, 2.5e-5


def fail(message):
    print(f"validate.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    stresslets = {}
    directions = {}  # per time: the fibres' directions (end to end, normalised)
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "fibers", "0", "fiber*.dat")))
    if not files:
        fail("no postProcessing/fibers/0/fiber*.dat: did pisoFoam run?")
    for path in files:
        columns = None
        for line in open(path):
            if line.startswith("# Time"):
                columns = line[1:].split()
                sxy = columns.index("S_xy")
                ends = [columns.index(f"endToEnd_{c}") for c in "xyz"]
            elif not line.startswith("#"):
                row = line.split()
                t = round(float(row[0]), 9)
                stresslets[t] = stresslets.get(t, 0.0) + float(row[sxy])
                e = [float(row[k]) for k in ends]
                norm = math.sqrt(sum(x * x for x in e))
                directions.setdefault(t, []).append([x / norm for x in e])

    def wall(name):
        path = os.path.join(case, "postProcessing", name, "0", "surfaceFieldValue.dat")
        if not os.path.exists(path):
            fail(f"no {path}")
        out = {}
        for line in open(path):
            if not line.startswith("#"):
                row = line.replace("(", " ").replace(")", " ").split()
                out[round(float(row[0]), 9)] = abs(float(row[1])) * 1000  # kinematic -> Pa
        return out

    bottom, top = wall("bottomStress"), wall("topStress")
    times = sorted(t for t in stresslets if t >= START and t in bottom and t in top)
    if len(times) < 10:
        fail(f"only {len(times)} steps after t = {START} s")
    free = MU * 2 * U / H
    rise = sum(0.5 * (bottom[t] + top[t]) - free for t in times) / len(times)
    particle = sum(stresslets[t] / V for t in times) / len(times)

    # Dilute theory: the fibres on their Jeffery orbits from their directions at times[0]
    orbits = Orbits(LENGTH, DIAMETER, MU, 2 * U / H)
    parametrised, integrated = orbits.check_orbit_mean()
    if abs(parametrised - integrated) > 1e-6 * integrated:
        fail(f"the orbit's mean by parametrisation {parametrised} and by integration {integrated}"
             " differ")
    if len(directions[times[0]]) != len(files):
        fail(f"{len(directions[times[0]])} fibre directions at t = {times[0]:g} s, {len(files)} fibres")
    orbit_sums = orbits.window_sums(directions[times[0]], times)
    on_orbits = sum(orbit_sums) / len(orbit_sums)
    measured = sum(sum(p[0] ** 2 * p[1] ** 2 for p in directions[t]) for t in times) / len(times)
    g = 2 * U / H
    def viscosity(coefficient, mean):  # 1 + sum_f c g p_x^2 p_y^2 / (V mu g)
        return 1 + coefficient * g * mean / (V * free)
    dilute_model = viscosity(orbits.model, on_orbits)
    long_time = orbits.isotropic_orbit_mean() * len(files)
    measured_viscosity = (free + rise) / free
    lines = [
        f"{len(files)} fibres, {len(times)} steps from t = {times[0]:g} to {times[-1]:g} s",
        f"fibre-free wall stress mu 2U/H: {free:.5e} Pa",
        f"mean wall stress increase: {rise:.5e} Pa",
        f"mean particle stress sum(S_xy)/V: {particle:.5e} Pa",
        f"ratio: {rise / particle:.5f} (momentum balance: 1 within 1 %)",
        f"relative viscosity (wall stress / mu 2U/H): {measured_viscosity:.4f}",
        f"dilute theory over the window, the fibres on Jeffery orbits (r_e {orbits.r_e:.2f}) from"
        f" their directions at t = {times[0]:g} s: {viscosity(orbits.batchelor, on_orbits):.4f}"
        f" (Batchelor's leading-order stresslet), {dilute_model:.4f} (the model's stresslet),"
        f" {viscosity(orbits.batchelor_cylinder, on_orbits):.4f} (Batchelor's cylinder to higher"
        f" order)",
        f"sum of p_x^2 p_y^2 over the window: measured {measured:.4f}, on Jeffery orbits"
        f" {on_orbits:.4f}; the model's stresslet at the measured directions in the undisturbed"
        f" shear: {viscosity(orbits.model, measured):.4f}",
        f"measured increase over the dilute one (the model's stresslet):"
        f" {(measured_viscosity - 1) / (dilute_model - 1):.4f}",
        f"long-time dilute theory (whole orbits from an isotropic start, period"
        f" {orbits.period:.1f} s): {viscosity(orbits.batchelor, long_time):.4f} (Batchelor's"
        f" leading-order stresslet), {viscosity(orbits.model, long_time):.4f} (the model's),"
        f" {viscosity(orbits.batchelor_cylinder, long_time):.4f} (Batchelor's cylinder)",
    ]
    os.makedirs(os.path.join(case, "validation", "output"), exist_ok=True)
    with open(os.path.join(case, "validation", "output", "balance.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    if abs(rise / particle - 1) >= 0.01:
        fail(f"the momentum balance is off by {rise / particle - 1:+.4f}")
    if measured_viscosity - 1 < 0.99 * (dilute_model - 1):
        fail(f"the viscosity increase {measured_viscosity - 1:.4f} is below the dilute theory's"
             f" {dilute_model - 1:.4f} with the model's stresslet: two-way the mesh carries the"
             " fibres' non-local self-interaction, which raises it (is the self-interaction"
             " counted twice?)")
    if len(files) != 200 or rise < 0.01 * free:
        fail(f"{len(files)} fibres (200 placed) raise the wall stress by {rise / free:.4f} of mu 2U/H"
             " (at least 0.01 expected)")


main()
