#!/usr/bin/env bash
# End-to-end test: a rigid fibre (L 1 mm, d 20 um, density 8000 in a fluid of 1000 and
# nu 1e-4, broadside, gravity -y) settling in a closed box of 8 L (pisoFoam, dt 1 ms, 50 steps,
# the flow at rest at the start), one-way and two-way at two uniform meshes, 16^3 (L/dx = 2)
# and 32^3 (L/dx = 4). The speed is the centre's over the last 10 steps.
#   - One-way: the same speed on both meshes (the fluid stays at rest) to 1e-9.
#   - Two-way: faster than one-way (the fibre drags the fluid along) and finite: the run
#     holds together. The ratio to one-way is printed for both meshes: it grows with L/dx
#     (the fibre's slender-body drag already holds its own long-range disturbance, which the
#     mesh then adds again; the correction is a later milestone of issue 24), and the test
#     requires that it does, so that it fails once the correction removes the dependence and
#     has to be changed to require mesh independence.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/two_way_case.sh"
e2e_init two_way_settling
e2e_need pisoFoam blockMesh python3
export LD_LIBRARY_PATH="${FIBERFOAM_BUILD_DIR:-$E2E_ROOT/build}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
cd "$E2E_TMP"

fibre='fibers { settling { centre (0.004 0.005 0.004); direction (1 0 0); } }'
for n in 16 32; do
    for c in oneWay twoWay; do
        d="n${n}_$c"
        tw_case "$d" "$n" 0.008 "(1 1 1)" wall
        tw_control "$d" 0.05 0.001 50 "$fibre" "coupling $c;"
        [ "$c" = oneWay ] || tw_fvoptions "$d"
        (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
            || { tail -n 20 "$d/log.pisoFoam"; e2e_fail "$d: pisoFoam failed"; }
    done
done
python3 - <<'PY' || e2e_fail "settling speeds (above)"
import math, sys
def speed(d):
    rows = [l.split() for l in open(d + "/postProcessing/fibers/0/fiber0.dat") if not l.startswith("#")]
    t = [float(r[0]) for r in rows]
    y = [float(r[10]) for r in rows]
    return -(y[-1] - y[-11]) / (t[-1] - t[-11])
v = {(n, c): speed(f"n{n}_{c}") for n in (16, 32) for c in ("oneWay", "twoWay")}
one = v[(16, "oneWay")]
print(f"one-way: {one:.5e} m/s (32^3: {v[(32, 'oneWay')]:.5e})")
ok = abs(v[(32, "oneWay")] / one - 1) < 1e-9
ratios = []
for n in (16, 32):
    r = v[(n, "twoWay")] / one
    ratios.append(r)
    print(f"two-way, {n}^3 (L/dx = {n // 8}): {v[(n, 'twoWay')]:.5e} m/s, {r:.4f} x one-way")
    ok = ok and math.isfinite(r) and 1 < r < 2
ok = ok and ratios[1] > ratios[0]
sys.exit(0 if ok else 1)
PY
e2e_pass "two-way settling runs at L/dx 2 and 4, faster than one-way, by more on the finer mesh (self-interaction not yet corrected)"
