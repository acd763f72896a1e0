#!/usr/bin/env bash
# End-to-end test: fibres cross cyclic patches whole. shearBox/periodic (cyclic in x
# and z, moving walls in y) with `flow frozen;` in the analytic shear U = (4.69 y, 0, 0),
# pisoFoam, dt = 0.005 s to 0.2 s, the cloud and the polylines written every 0.01 s.
# Two fibres of the rigid fibre (L = 1.4 mm, 10 segments): "crossingX" starts at
# x = 4.2 mm, y = 4 mm and crosses the cyclic pair xMin/xMax whole within 0.1 s;
# "acrossZ" is placed across the cyclic pair zMin/zMax (its segments beyond z = 5 mm are
# inside the mesh only as their periodic images: accepted).
#   - Coupled against the standalone runner in the unbounded shear (the same fibres, the
#     same dt): every end and joint of both fibres, at every write time, to 1e-10 L.
#   - After the crossing every segment of crossingX lies beyond x = 5 mm (unwrapped) and
#     its particle one period back, inside the mesh; the length error stays <= 1e-12.
#   - A restart from t = 0.05 s (crossingX half across) equals the uninterrupted run
#     (time series and polylines) to 1e-10 L.
#   - Decomposed on 2 ranks (method simple, split at x = 0: the crossing hands the image
#     from processor1 to processor0; the cyclic pair xMin/xMax is split between them)
#     equals serial to 1e-10 L; reconstructPar brings back the 20 segments.
#   - ParaView (pvbatch) opens the cloud after the crossing: 20 points inside the mesh;
#     foamToVTK converts it.
#   - A fibre that crosses xMax and then reaches the top wall is removed there
#     (outOfMeshPolicy remove); one placed beyond the wall (its image is not in the mesh
#     either) is a FatalIOError naming it and its image.
#   - A rotational cyclic pair is a FatalIOError naming the patch.
. "$(dirname "$0")/common.sh"
e2e_init periodic
e2e_need pisoFoam icoFoam blockMesh postProcess foamDictionary foamToVTK decomposePar reconstructPar mpirun python3 cargo pvbatch xvfb-run
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

L=1.4e-3
root="$E2E_TMP/shearBox"
base="$root/base"
cp -r "$root/periodic" "$base"
printf 'endTime 0.2;\ndeltaT 0.005;\nwriteInterval 0.01;\n' > "$base/system/testMode"
fibres() { # $1: centre of crossingX's companion (acrossZ)
    cat <<EOF
fibers
{
    type            fiberCloud;
    libs            ("libfiberFoam.so");
    rhoInf          \$density;
    flow            frozen;
    seriesInterval  1;
    writeAtStart    yes;        // the test reads the initial cloud in 0/
    fiberProperties
    {
        segments        10;
        length          $L;
        diameter        7.8e-6;
        density         1380;
        youngsModulus   2e9;
    }
    fibers
    {
        crossingX   { centre (0.0042 0.004 0);   direction (1 0.5 0); }
        acrossZ     { centre $1; direction (1 0 1); }
    }
}
EOF
}
fibres "(0 -0.002 0.0049)" > "$base/system/fiberCloud"
e2e_prepare "$base"
touch "$base/base.foam"

# The bad placement: acrossZ beyond the top wall (y = 5.6 mm); no periodic image helps
bad="$root/bad"
cp -r "$base" "$bad"
fibres "(0 0.0056 0.0049)" > "$bad/system/fiberCloud"
set +e
(cd "$bad" && pisoFoam > log.pisoFoam 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || e2e_fail "a fibre placed beyond the wall: pisoFoam exited 0"
grep -q "Fibre 1 ('acrossZ') is placed outside the mesh" "$bad/log.pisoFoam" \
    && grep -q "so is its periodic image" "$bad/log.pisoFoam" \
    || { tail -n 20 "$bad/log.pisoFoam"; e2e_fail "a fibre placed beyond the wall: no FatalIOError naming it and its image"; }

# A rotational cyclic pair (xMin/xMax turned half a revolution about y) is not
# supported: a FatalIOError naming the patch, which stops the solver (icoFoam: it
# constructs the function object before anything of the flow needs the transform)
rot="$root/rotational"
cp -r "$base" "$rot"
python3 - "$rot/system/blockMeshDict" <<'PY' || e2e_fail "cannot edit the blockMeshDict"
import sys
path = sys.argv[1]
text = open(path).read()
for a, b in (("xMin", "xMax"), ("xMax", "xMin")):
    old = f"    {a}\n    {{\n        type            cyclic;\n        neighbourPatch  {b};\n"
    if text.count(old) != 1:
        sys.exit(f"patch {a} found {text.count(old)} times in {path}")
    text = text.replace(old, old + "        transform       rotational;\n"
                        "        rotationAxis    (0 1 0);\n        rotationCentre  (0 0 0);\n")
open(path, "w").write(text)
PY
(cd "$rot" && blockMesh > log.blockMesh.rotational 2>&1) || e2e_fail "rotational: blockMesh failed"
set +e
(cd "$rot" && icoFoam > log.icoFoam 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] && grep -q "FOAM FATAL IO ERROR" "$rot/log.icoFoam" \
    && grep -q "cyclic patch xMin (pair xMin/xMax) is rotational" "$rot/log.icoFoam" \
    || { tail -n 20 "$rot/log.icoFoam"; e2e_fail "rotational cyclic: exit $rc, no FatalIOError naming xMin"; }

# A fibre that crosses xMax and then leaves through the top wall (it turns towards
# the y direction: a segment centre beyond y = 5 mm after about 0.05 s) is removed
# (outOfMeshPolicy remove), at a position beyond the wall
wall="$root/wall"
cp -r "$base" "$wall"
cat > "$wall/system/fiberCloud" <<EOF
fibers
{
    type            fiberCloud;
    libs            ("libfiberFoam.so");
    rhoInf          \$density;
    flow            frozen;
    patchInteraction { top { type escape; } }
    fiberProperties { segments 10; length $L; diameter 7.8e-6; density 1380; youngsModulus 2e9; }
    fibers          { towardsWall { centre (0.0047 0.0045 0); direction (1 -1 0); } }
}
EOF
(cd "$wall" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$wall/log.pisoFoam"; e2e_fail "wall: pisoFoam failed"; }
removal="$(python3 - "$wall" <<'PY'
import glob, re, sys
f = glob.glob(sys.argv[1] + "/postProcessing/fibers/0/escaped.dat")
rows = [l.split() for l in open(f[0]) if l.strip() and not l.startswith("#")] if f else []
if len(rows) != 1 or rows[0][1] != "0":
    sys.exit(f"escaped.dat: {rows or 'none'} (expected fibre 0 once)")
if rows[0][3] != "top":
    sys.exit(f"escaped.dat: left through '{rows[0][3]}', expected the top wall")
x, y, z = (float(v) for v in re.findall(r"[-+0-9.eE]+", " ".join(rows[0][5:]))[:3])
if not y > 0.005 or not x > 0.005:
    sys.exit(f"removed at ({x}, {y}, {z}): expected beyond the top wall (y > 0.005) after crossing xMax (x > 0.005)")
print(f"t = {rows[0][0]} at ({x:.4e} {y:.4e} {z:.4e})")
PY
)" || e2e_fail "wall: $removal"

# Uninterrupted, serial
serial="$root/serial"
cp -r "$base" "$serial"
(cd "$serial" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$serial/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
(cd "$serial" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the function object did not run"
grep -q "zMin/zMax translation (0 0 0.01)" "$serial/log.pisoFoam" \
    && grep -q "xMin/xMax translation (0.01 0 0)" "$serial/log.pisoFoam" \
    || e2e_fail "the log does not give the translations of xMin/xMax and zMin/zMax"
grep -q "left the mesh" "$serial/log.pisoFoam" && e2e_fail "a fibre left the mesh: $(grep -m1 'left the mesh' "$serial/log.pisoFoam")"

# The cloud: crossingX across, whole, at its image; acrossZ placed across zMax
cloud="$(python3 - "$serial" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/../tools")
import lagrangianCloud as lc
T = [(0.01, 0, 0), (0, 0, 0.01)]
def check(time):
    fibres = lc.read_cloud(sys.argv[1], time)
    worst_off, worst_left, outside = 0.0, 0.0, 0
    for segs in fibres.values():
        for s in segs:
            ns, off, left = lc.periods(s["unwrapped"], s["position"], T)
            worst_off, worst_left = max(worst_off, off), max(worst_left, left)
            outside += any(abs(c) > 0.005 + 1e-12 for c in s["position"])
    if outside or worst_off > 1e-9 or worst_left > 1e-12 or sum(map(len, fibres.values())) != 20:
        sys.exit(f"t = {time}: {outside} particles outside the box, images off whole periods by"
                 f" {worst_off:g} of a period and {worst_left:g} m, {sum(map(len, fibres.values()))} segments")
    return fibres
start, end = check("0"), check("0.2")
z0 = max(s["unwrapped"][2] for s in start[1])
if not z0 > 0.005:
    sys.exit(f"acrossZ does not start across zMax: largest z {z0}")
x1 = min(s["unwrapped"][0] for s in end[0])
if not x1 > 0.005 or not all(lc.periods(s["unwrapped"], s["position"], T)[0][0] == 1 for s in end[0]):
    sys.exit(f"crossingX has not crossed xMax whole at t = 0.2: smallest unwrapped x {x1}")
print(f"{z0:.6e} {x1:.6e}")
PY
)" || e2e_fail "cloud: $cloud"
read -r z0 x1 <<< "$cloud"

lengthError="$(python3 - "$serial" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/../tools")
import fiberSeries
_, s = fiberSeries.coupled_series(sys.argv[1])
if sorted(s) != [0, 1] or any(len(r) != 40 for r in s.values()):
    sys.exit(f"series: fibres {sorted(s)}, rows {[len(r) for r in s.values()]} (expected 2 fibres, 40 rows)")
print(f"{max(r['length_error'] for rs in s.values() for r in rs):.3e}")
PY
)" || e2e_fail "time series: $lengthError"
python3 -c "import sys; sys.exit(0 if $lengthError <= 1e-12 else 1)" \
    || e2e_fail "length error $lengthError (tolerance 1e-12)"

# The standalone runner, the same fibres in the unbounded shear
scene="$root/standalone.toml"
cat > "$scene" <<EOF
[fluid]
viscosity = 1.0
density = 1000.0
[flow]
type = "shear"
shear_rate = 4.69
[time]
dt = 0.005
end = 0.2
write_interval = 0.01
[[fiber]]
segments = 10
length = $L
diameter = 7.8e-6
density = 1380.0
youngs_modulus = 2e9
centre = [0.0042, 0.004, 0.0]
direction = [1.0, 0.5, 0.0]
[[fiber]]
segments = 10
length = $L
diameter = 7.8e-6
density = 1380.0
youngs_modulus = 2e9
centre = [0.0, -0.002, 0.0049]
direction = [1.0, 0.0, 1.0]
EOF
(cd "$E2E_ROOT" && cargo run --release -q -p fiberfoam-cli -- run "$scene" --out "$root/standalone") \
    > "$root/log.standalone" 2>&1 || { tail -n 20 "$root/log.standalone"; e2e_fail "the standalone runner failed"; }
standalone="$(python3 "$E2E_ROOT/tests/e2e/compare_polylines.py" "$serial/VTK/fibers/fibers.vtp.series" \
    "$root/standalone/fibers.vtp.series" "$L" --min-files 21 2>&1)" || e2e_fail "coupled vs standalone: $standalone"
read -r errStandalone nStandalone xStandalone <<< "$standalone"
python3 -c "import sys; sys.exit(0 if $errStandalone <= 1e-10 else 1)" \
    || e2e_fail "coupled vs standalone: max |x_c - x_s| / L = $errStandalone over $nStandalone times (tolerance 1e-10)"

# Restart from t = 0.05 s: crossingX half across xMax
restart="$root/restart"
mkdir -p "$restart"
cp -r "$serial/constant" "$serial/system" "$serial/0.05" "$restart/"
foamDictionary -entry startTime -set 0.05 "$restart/system/controlDict" > /dev/null
(cd "$restart" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$restart/log.pisoFoam"; e2e_fail "the restart failed"; }
grep -q "restored 2 of 2 fibres" "$restart/log.pisoFoam" || e2e_fail "the restart did not restore the fibres"
half="$(python3 - "$serial" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/../tools")
import lagrangianCloud as lc
x = [s["unwrapped"][0] for s in lc.read_cloud(sys.argv[1], "0.05")[0]]
print(sum(v > 0.005 for v in x))
PY
)"
[ "$half" -gt 0 ] && [ "$half" -lt 10 ] || e2e_fail "crossingX is not across xMax at t = 0.05 ($half of 10 segments beyond)"
restartSeries="$(python3 - "$serial" "$restart" <<'PY'
import sys
sys.path.insert(0, sys.argv[1] + "/../tools")
import fiberSeries
a, b = (fiberSeries.coupled_series(c)[1] for c in sys.argv[1:3])
worst, rows = 0.0, 0
for f in (0, 1):
    ra = {round(r["time"], 9): r for r in a[f]}
    for r in b[f]:
        q = ra.get(round(r["time"], 9))
        if q is None or r["time"] <= 0.05:
            continue
        worst = max([worst] + [abs(x - y) for x, y in zip(r["end_to_end"], q["end_to_end"])])
        rows += 1
if rows < 60:
    sys.exit(f"only {rows} common rows after t = 0.05")
print(f"{worst / 1.4e-3:.3e} {rows}")
PY
)" || e2e_fail "restart series: $restartSeries"
read -r errRestartSeries rowsRestart <<< "$restartSeries"
restartLines="$(python3 "$E2E_ROOT/tests/e2e/compare_polylines.py" "$serial/VTK/fibers/fibers.vtp.series" \
    "$restart/VTK/fibers/fibers.vtp.series" "$L" --after 0.05 --min-files 15 2>&1)" || e2e_fail "restart polylines: $restartLines"
read -r errRestart nRestart _ <<< "$restartLines"
python3 -c "import sys; sys.exit(0 if $errRestart <= 1e-10 and $errRestartSeries <= 1e-10 else 1)" \
    || e2e_fail "restart vs uninterrupted: polylines $errRestart L, end-to-end $errRestartSeries L (tolerance 1e-10)"

# 2 ranks
par="$root/parallel"
cp -r "$base" "$par"
(cd "$par" && decomposePar > log.decomposePar 2>&1) || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
(cd "$par" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the function object did not run in parallel"
grep -q "left the mesh" "$par/log.pisoFoam" && e2e_fail "parallel: a fibre left the mesh: $(grep -m1 'left the mesh' "$par/log.pisoFoam")"
count() { sed -n 's/^\([0-9][0-9]*\)$/\1/p' "$1" 2>/dev/null | head -n 1; }
p1start="$(count "$par/processor1/0/lagrangian/fibers/positions")"
p0end="$(count "$par/processor0/0.2/lagrangian/fibers/positions")"
(cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) || { tail -n 20 "$par/log.reconstructPar"; e2e_fail "reconstructPar failed"; }
nRec="$(count "$par/0.2/lagrangian/fibers/positions")"
[ "${nRec:-0}" = 20 ] || e2e_fail "reconstructed cloud at t = 0.2 holds ${nRec:-no} segments, expected 20"
parallel="$(python3 "$E2E_ROOT/tests/e2e/compare_polylines.py" "$serial/VTK/fibers/fibers.vtp.series" \
    "$par/VTK/fibers/fibers.vtp.series" "$L" --min-files 21 2>&1)" || e2e_fail "parallel vs serial: $parallel"
read -r errParallel nParallel _ <<< "$parallel"
python3 -c "import sys; sys.exit(0 if $errParallel <= 1e-10 else 1)" \
    || e2e_fail "parallel vs serial: max |x_par - x_ser| / L = $errParallel (tolerance 1e-10)"

# foamToVTK converts the cloud after the crossing (20 points, unwrappedCentre among the fields)
(cd "$serial" && foamToVTK -latestTime > log.foamToVTK 2>&1) || { tail -n 20 "$serial/log.foamToVTK"; e2e_fail "foamToVTK failed"; }
vtkCloud="$(ls "$serial"/VTK/lagrangian/fibers/*.vtp 2>/dev/null | head -n 1)"
[ -n "$vtkCloud" ] && grep -aq "NumberOfPoints='20'" "$vtkCloud" && grep -aq "Name='unwrappedCentre'" "$vtkCloud" \
    || e2e_fail "foamToVTK: no lagrangian cloud of 20 points with unwrappedCentre in $serial/VTK/lagrangian/fibers"

# ParaView opens the cloud after the crossing
rc=0
e2e_pvbatch "$root/pvbatch.log" "$E2E_ROOT/tests/paraview/checkPeriodicCloud.py" --case "$serial" \
    --cloud fibers --time 0.2 --points 20 --crossed-beyond 0.005 || rc=$?
cat "$root/pvbatch.log"
line="$(grep -E '^(PASS|FAIL): ' "$root/pvbatch.log" | tail -n 1)"
if [ "$rc" -ne 0 ] || [ "${line#PASS}" = "$line" ]; then
    e2e_fail "pvbatch exit $rc: ${line:-no verdict}"
fi

e2e_pass "crossingX crossed xMax whole (unwrapped x >= $x1 m at t = 0.2, particles one period back), acrossZ placed across zMax (z up to $z0 m); coupled vs standalone: max |x_c - x_s| / L = $errStandalone over $nStandalone times; length error <= $lengthError; restart from t = 0.05 (crossingX $half of 10 segments across): polylines $errRestart L, end-to-end $errRestartSeries L over $rowsRestart rows; 2 ranks vs serial: $errParallel L (processor1 holds ${p1start:-0} segments at t = 0, processor0 ${p0end:-0} at t = 0.2), reconstructPar $nRec segments; foamToVTK converts the cloud; ParaView: ${line#PASS: }; a fibre that crossed xMax and then a wall: removed ($removal); a fibre placed beyond the wall: FatalIOError; a rotational cyclic pair: FatalIOError naming xMin (tolerances 1e-10 L, length error 1e-12)"
