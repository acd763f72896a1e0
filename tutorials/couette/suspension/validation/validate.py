"""The Couette suspension's momentum balance and relative viscosity.

    python3 validation/validate.py [CASE]

In a steady plane Couette flow with force-free particles the mean of the two walls' shear
stress exceeds the fibre-free mu 2U/H by the volume average of the particle stress,
sum_f S_xy,f / V (integrate d tau/dy + f_x = 0 across the gap twice). Reads the walls' stress
(postProcessing/bottomStress, topStress: wallShearStress averaged over each wall, every step)
and the fibres' stresslets (postProcessing/fibers/0/fiber*.dat, column S_xy), averages both
over t >= 0.1 s (after the start-up: H^2/nu = 0.04 s), and fails unless they agree within 1 %
and the 200 fibres raise the wall stress by at least 1 % of mu 2U/H.
Prints the suspension's relative viscosity, the wall stress over mu 2U/H. Writes
validation/output/balance.txt.
"""
import glob
import os
import sys

MU, U, H, V, START = 1000 * 1e-4, 0.01, 0.002, 0.004 * 0.002 * 0.002, 0.1


def fail(message):
    print(f"validate.py: ERROR: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    stresslets = {}
    files = glob.glob(os.path.join(case, "postProcessing", "fibers", "0", "fiber*.dat"))
    if not files:
        fail("no postProcessing/fibers/0/fiber*.dat: did pisoFoam run?")
    for path in files:
        column = None
        for line in open(path):
            if line.startswith("# Time"):
                column = line[1:].split().index("S_xy")
            elif not line.startswith("#"):
                row = line.split()
                t = round(float(row[0]), 9)
                stresslets[t] = stresslets.get(t, 0.0) + float(row[column])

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
    lines = [
        f"{len(files)} fibres, {len(times)} steps from t = {times[0]:g} to {times[-1]:g} s",
        f"fibre-free wall stress mu 2U/H: {free:.5e} Pa",
        f"mean wall stress increase: {rise:.5e} Pa",
        f"mean particle stress sum(S_xy)/V: {particle:.5e} Pa",
        f"ratio: {rise / particle:.5f} (momentum balance: 1 within 1 %)",
        f"relative viscosity (wall stress / mu 2U/H): {(free + rise) / free:.4f}",
    ]
    os.makedirs(os.path.join(case, "validation", "output"), exist_ok=True)
    with open(os.path.join(case, "validation", "output", "balance.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    if abs(rise / particle - 1) >= 0.01:
        fail(f"the momentum balance is off by {rise / particle - 1:+.4f}")
    if len(files) != 200 or rise < 0.01 * free:
        fail(f"{len(files)} fibres (200 placed) raise the wall stress by {rise / free:.4f} of mu 2U/H"
             " (at least 0.01 expected)")


main()
