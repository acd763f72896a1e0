#!/usr/bin/env bash
# End-to-end test 4: both solvers run the tutorial (test mode, 45 s of fibre
# motion): shearBox/rigid with pisoFoam, shearBox/rigidSimpleFoam with simpleFoam,
# where each iteration advances the fibre by fiberDeltaT. Both keep the exact shear
# and step the fibre by the same 0.05 s, so their fibre trajectories agree within
# 1e-6 of the fibre length (the tolerance of validation/validate.py), and the
# fibre has started its flip (turned by more than 90 degrees).
. "$(dirname "$0")/common.sh"
e2e_init both_solvers
e2e_need pisoFoam simpleFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases

for c in rigid rigidSimpleFoam; do
    if ! "$E2E_TMP/shearBox/$c/Allrun" -test > "$E2E_TMP/$c.log" 2>&1; then
        tail -n 30 "$E2E_TMP/$c.log"
        e2e_fail "$c/Allrun -test failed (see $E2E_TMP/$c.log)"
    fi
    grep -E "^PASS: shear kept|done in" "$E2E_TMP/$c.log" || true
done

verdict="$(python3 - "$E2E_TMP/shearBox" <<'PY'
import math, os, sys
base = sys.argv[1]
sys.path.insert(0, os.path.join(base, "tools"))
import fiberSeries as fs
_, piso = fs.coupled_series(os.path.join(base, "rigid"))
_, simple = fs.coupled_series(os.path.join(base, "rigidSimpleFoam"))
piso, simple = piso[0], simple[0]
length = 1.4e-3
dt = 0.05
by_step = {round(r["time"] / dt): r for r in piso}
worst, matched = 0.0, 0
for r in simple:
    p = by_step.get(round(r["time"] / dt))
    if p is None:
        continue
    matched += 1
    d = math.dist(p["end_to_end"], r["end_to_end"]) / length
    worst = max(worst, d)
turned = math.degrees(abs(fs.turned_angle(simple)[-1]))
# The VTK series of both: physical times (simpleFoam's iterations counted in
# fibre time), the same in both runs
import json
def series_times(case):
    with open(os.path.join(base, case, "VTK", "fibers", "fibers.vtp.series")) as f:
        return [e["time"] for e in json.load(f)["files"]]
vtk_piso, vtk_simple = series_times("rigid"), series_times("rigidSimpleFoam")
vtk_off = max((abs(a - b) for a, b in zip(vtk_piso, vtk_simple)), default=1.0)
if len(vtk_piso) != len(vtk_simple) or len(vtk_piso) < 2 or vtk_off > 1e-9:
    print(f"FAIL the VTK series' times differ: pisoFoam {vtk_piso}, simpleFoam {vtk_simple}")
    sys.exit(0)
ok = matched >= len(piso) - 1 and len(simple) >= len(piso) - 1 and worst <= 1e-6 and turned > 90
print(("PASS" if ok else "FAIL")
      + f" pisoFoam {len(piso)} rows to t = {piso[-1]['time']:g} s, simpleFoam {len(simple)} rows"
      f" to fibre time {simple[-1]['time']:g} s, {matched} matched;"
      f" max |e_piso - e_simple| / L = {worst:.3e} (tolerance 1e-6);"
      f" simpleFoam fibre turned by {turned:.1f} degrees;"
      f" VTK series at the same physical times ({len(vtk_piso)} files, to {vtk_simple[-1]:g} s)")
PY
)" || e2e_fail "comparing the two runs failed: $verdict"
case "$verdict" in
    PASS*) e2e_pass "both solvers ran the tutorial: ${verdict#PASS }" ;;
    *) e2e_fail "${verdict#FAIL }" ;;
esac
