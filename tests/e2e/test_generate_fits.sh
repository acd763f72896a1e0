#!/usr/bin/env bash
# End-to-end test: 'generate' draws only fibres that lie wholly inside the mesh.
# The rigid shear box (walls at y = +-5 mm) with 40 fibres of 1.4 mm whose random
# centres are drawn in a box reaching 1 mm past the top wall: the candidates
# with a segment centre or end outside the mesh are drawn again (counted in the
# log), no fibre leaves the mesh in the first steps, and a run on 2 processors
# draws the same fibres. A box wholly outside the mesh is refused, naming it.
. "$(dirname "$0")/common.sh"
e2e_init generate_fits
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
gen() { # BOX
    printf 'generate\n{\n    number      40;\n    seed        3;\n    box         %s;\n}\n' "$1"
}
for mode in serial parallel outside; do
    dir="$E2E_TMP/shearBox/$mode"
    e2e_rigid_case "$dir" 0.5
    e2e_add_entry "$dir/system/fiberCloud" "flow            frozen;"
    sed -i "s/^writeInterval .*/writeInterval   0.5;/" "$dir/system/controlDict"
    box="((-0.004 0.001 -0.004) (0.004 0.006 0.004))"
    [ "$mode" = outside ] && box="((-0.004 0.0055 -0.004) (0.004 0.007 0.004))"
    e2e_replace_fibers "$dir/system/fiberCloud" "$(gen "$box")"
    e2e_prepare "$dir" "$mode"
done

ser="$E2E_TMP/shearBox/serial"
par="$E2E_TMP/shearBox/parallel"
(cd "$ser" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$ser/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
(cd "$ser" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the fibres did not run"
(cd "$par" && decomposePar > log.decomposePar 2>&1) || e2e_fail "decomposePar failed"
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }

redrawn() { sed -n 's/.*generate: every fibre wholly inside the mesh; \([0-9]*\) candidates outside it drawn again.*/\1/p' "$1" | head -n 1; }
rs="$(redrawn "$ser/log.pisoFoam")"
rp="$(redrawn "$par/log.pisoFoam")"
# A fifth of the box's height lies above the wall, and more fibres reach past it
[ "${rs:-0}" -ge 5 ] || e2e_fail "serial: ${rs:-no} candidates drawn again (the box reaches past the wall: expected at least 5)"
[ "$rs" = "$rp" ] || e2e_fail "2 processors drew $rp candidates again, serial $rs"
for d in "$ser" "$par"; do
    [ ! -e "$d/postProcessing/fibers/0/escaped.dat" ] \
        || e2e_fail "$(basename "$d"): fibres left the mesh: $(grep -v '^#' "$d/postProcessing/fibers/0/escaped.dat" | head -n 3)"
    grep -q "fiberCloud fibers: 40 fibres" "$d/log.pisoFoam" || e2e_fail "$(basename "$d"): not 40 fibres stepping"
done
result="$(python3 - "$ser" "$par" <<'PY'
import pathlib, sys
def centres(case):
    out = {}
    for f in sorted(pathlib.Path(case, "postProcessing", "fibers", "0").glob("fiber*.dat")):
        rows = [l.split() for l in f.read_text().splitlines() if l.strip() and not l.startswith("#")]
        out[f.name] = [float(x) for x in rows[-1][9:12]]
    return out
a, b = centres(sys.argv[1]), centres(sys.argv[2])
if len(a) != 40 or sorted(a) != sorted(b):
    sys.exit(f"series files: serial {len(a)}, parallel {len(b)}")
worst = max(max(abs(x - y) for x, y in zip(a[k], b[k])) for k in a)
top = max(v[1] for v in a.values())
if worst > 1e-12:
    sys.exit(f"the fibre centres differ between serial and 2 processors by {worst:.3e} m")
if top >= 0.005:
    sys.exit(f"a fibre centre at y = {top} is not below the wall")
print(f"{worst:.1e} {top:.4e}")
PY
)" || e2e_fail "$result"

out="$E2E_TMP/shearBox/outside"
if (cd "$out" && pisoFoam > log.pisoFoam 2>&1); then
    e2e_fail "a generate box wholly outside the mesh ran"
fi
grep -q "did not lie wholly inside the mesh in 1000 draws each" "$out/log.pisoFoam" \
    || { tail -n 20 "$out/log.pisoFoam"; e2e_fail "outside: the error does not say the fibres do not fit"; }
grep -q "Give a 'box' inside the flow domain" "$out/log.pisoFoam" || e2e_fail "outside: the error names no fix"
e2e_pass "$rs candidates drawn again (the same on 2 processors), no fibre left the mesh, serial and 2 processors alike ($result); a box outside refused"
