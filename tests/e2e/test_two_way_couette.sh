#!/usr/bin/env bash
# End-to-end test: the momentum balance of a two-way Couette flow with fibres. Plane Couette
# flow between walls moving at -U and +U (4 x 2 x 2 mm, 32 x 16 x 16 cells, U 0.01 m/s: shear
# rate 10/s; nu 1e-4, rho 1000, cyclic in x and z), 200 neutrally buoyant rigid fibres (L 1 mm,
# d 25 um, 20 segments) placed at random in the middle of the gap, two-way (semi-implicit,
# corrected drag), pisoFoam with 4 correctors, dt 2.5 ms (nu dt/dx^2 16), to t = 0.35 s.
# In a steady plane Couette flow with force-free particles, the wall shear stress (the mean of
# the two walls) exceeds the fibre-free mu 2U/H by the volume average of the particle stress,
# sum_f S_xy,f / V (the first moment of the fibres' forces on the fluid; docs/two-way.md).
#   - Over t = 0.1 to 0.35 s (after the start-up, 6 times the gap's viscous time H^2/nu): the
#     mean wall stress increase equals the mean of sum(S_xy)/V within 1 %. Step by step they
#     differ by up to a few per cent while the fibres turn: the fluid stores momentum as the
#     stress changes.
#   - The increase is positive and at least 1 % of mu 2U/H (the fibres do thicken the flow).
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/two_way_case.sh"
e2e_init two_way_couette
e2e_need pisoFoam blockMesh python3
export LD_LIBRARY_PATH="${FIBERFOAM_BUILD_DIR:-$E2E_ROOT/build}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cd "$E2E_TMP"
export NU=1e-4
fibres='generate { number 200; seed 1; box ((0 0.0006 0) (0.004 0.0014 0.002)); segments 20; diameter 2.5e-5; density 1000; }'
tw_couette_case couette 32 16 16 0.004 0.002 0.002 0.01
tw_control couette 0.35 0.0025 140 "$fibres" "coupling twoWay; gravity no; maxFiberFiles 1000;"
sed -i "s/PISO { nCorrectors 2;/PISO { nCorrectors 4;/" couette/system/fvSolution
tw_wall_stress couette
tw_fvoptions couette "semiImplicit yes;"
(cd couette && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 couette/log.pisoFoam; e2e_fail "pisoFoam failed"; }
python3 - couette <<'PY' || e2e_fail "momentum balance (above)"
import glob, sys
case = sys.argv[1]
mu, U, H, V, t0 = 1000 * 1e-4, 0.01, 0.002, 0.004 * 0.002 * 0.002, 0.1
S = {}
files = glob.glob(f"{case}/postProcessing/fibers/0/fiber*.dat")
for f in files:
    for line in open(f):
        if line.startswith("# Time"):
            k = line[1:].split().index("S_xy")
        elif not line.startswith("#"):
            r = line.split()
            t = round(float(r[0]), 9)
            S[t] = S.get(t, 0.0) + float(r[k])
def wall(name):
    out = {}
    for line in open(f"{case}/postProcessing/{name}/0/surfaceFieldValue.dat"):
        if not line.startswith("#"):
            r = line.replace("(", " ").replace(")", " ").split()
            out[round(float(r[0]), 9)] = abs(float(r[1])) * 1000   # kinematic to Pa
    return out
bottom, top = wall("bottomStress"), wall("topStress")
ts = sorted(t for t in S if t >= t0 and t in bottom)
free = mu * 2 * U / H
rise = [0.5 * (bottom[t] + top[t]) - free for t in ts]
particle = [S[t] / V for t in ts]
r = sum(rise) / sum(particle)
print(f"{len(files)} fibres, {len(ts)} steps from t = {ts[0]} to {ts[-1]} s; mu 2U/H = {free:.4e} Pa")
print(f"mean wall stress increase {sum(rise) / len(ts):.5e} Pa, mean sum(S_xy)/V {sum(particle) / len(ts):.5e} Pa:"
      f" ratio {r:.5f} (within 1 %)")
worst = max(abs(a / b - 1) for a, b in zip(rise, particle))
print(f"step by step: largest difference {worst:.4f} of the particle stress (the fluid's storage)")
ok = len(files) == 200 and abs(r - 1) < 0.01 and sum(rise) / len(ts) > 0.01 * free
sys.exit(0 if ok else 1)
PY
e2e_pass "two-way Couette: the wall shear stress increase equals the fibres' volume-averaged particle stress within 1 %"
