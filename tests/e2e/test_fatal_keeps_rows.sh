#!/usr/bin/env bash
# End-to-end test: a fatal error of the fibres in the middle of a run loses no row of the
# time series already written. shearBox/rigid with the fibre near the upper wall
# (centre y = 4.5 mm, the wall at 5 mm, which lets it escape: `patchInteraction { top {
# type escape; } }`, walls rebound by default) and `outOfMeshPolicy fatal;`: the fibre turns
# during its first flip (about t = 37 s) until its end leaves the mesh, and pisoFoam stops
# with the error naming the segment. The solver last wrote at t = 30 s (writeInterval 10);
# the rows of every step after it, up to the one before the error, must be in fiber0.dat.
. "$(dirname "$0")/common.sh"
e2e_init fatal_keeps_rows
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

dir="$E2E_TMP/shearBox/nearWall"
e2e_rigid_case "$dir" 45
e2e_replace "$dir/system/fiberCloud" \
    "centre      (0 0 0);" "centre      (0 0.0045 0);" \
    "    seriesInterval  1;"$'\n' "    seriesInterval  1;"$'\n'"    outOfMeshPolicy fatal;"$'\n'"    patchInteraction { top { type escape; } }"$'\n'
e2e_prepare "$dir"
set +e
(cd "$dir" && pisoFoam > log.pisoFoam 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || e2e_fail "pisoFoam ran to the end: the fibre never left the mesh"
grep -q "is outside the mesh" "$dir/log.pisoFoam" \
    || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "pisoFoam failed without the out-of-mesh error"; }

# The error's time, the last write time before it, and the series' last row.
result="$(python3 - "$dir" <<'PY'
import sys, pathlib, re
case = pathlib.Path(sys.argv[1])
log = (case / "log.pisoFoam").read_text()
m = re.search(r"outside the mesh at position .*, time ([0-9.eE+-]+)", log)
if not m:
    sys.exit("no time in the out-of-mesh error")
t_error = float(m.group(1))
written = [float(p.name) for p in case.iterdir()
           if re.fullmatch(r"[0-9.eE+-]+", p.name) and float(p.name) > 0]
last_write = max(written) if written else 0.0
f = sorted(case.glob("postProcessing/fibers/*/fiber0.dat"))[0]
rows = [float(l.split()[0]) for l in f.read_text().splitlines()
        if l.strip() and not l.startswith("#")]
dt = 0.05
# Every step up to the one before the error, none missing.
expected = round(t_error / dt) - 1
print(f"{t_error:g} {last_write:g} {rows[-1]:g} {len(rows)} {expected}")
PY
)" || e2e_fail "cannot read the run: $result"
read -r t_error last_write last_row nrows expected <<< "$result"
echo "error at t = $t_error s, last write time $last_write s, last row t = $last_row s, $nrows rows (steps before the error: $expected)"
python3 -c "import sys; e, w = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if e > w + 1 else 1)" "$t_error" "$last_write" \
    || e2e_fail "the error at t = $t_error s is not well after the last write time $last_write s: the test shows nothing"
[ "$nrows" -eq "$expected" ] \
    || e2e_fail "fiber0.dat has $nrows rows (last t = $last_row s); $expected steps ran before the error at t = $t_error s (the last write time was $last_write s)"
e2e_pass "the fibre left the mesh at t = $t_error s (outOfMeshPolicy fatal), after the last write time $last_write s: fiber0.dat holds all $nrows rows up to t = $last_row s"
