#!/usr/bin/env bash
# End-to-end test: the Eulerian fibre fields (fields (numberDensity volumeFraction
# orientation velocity);) in the periodic shear box with 2000 fibres in random
# directions (generate, seed 3), pisoFoam, two steps of 1e-4 s, written at each:
# - every field equals the deposit of the cloud written with it, cell by cell
#   (check_fields.py: 1e-10 of its largest value, both read from files of
#   12 significant digits), and the number density
#   integrates to 2000;
# - the mean orientation tensor is I/3 within 4 standard errors of 2000 random
#   directions;
# - decomposed onto 3 random-block subdomains (manual) and reconstructed, the
#   fields equal the serial run's to 1e-10;
# - ParaView's reader finds the four fields on the mesh.
. "$(dirname "$0")/common.sh"
e2e_init fields
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3 pvbatch xvfb-run
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"

for c in serial parallel; do
    dir="$box/$c"
    cp -r "$box/periodic" "$dir"
    e2e_replace "$dir/system/fiberCloud" "number          200;" "number          2000;" \
        "seed            7;" "seed            3;"
    e2e_add_entry "$dir/system/fiberCloud" "fields          (numberDensity volumeFraction orientation velocity);"
    e2e_add_entry "$dir/system/fiberCloud" "writeVTK        no;"
    printf 'endTime 0.0002;\nwriteInterval 0.0001;\ndeltaT 0.0001;\n' > "$dir/system/testMode"
    e2e_prepare "$dir" "$c"
done
(cd "$box/serial" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$box/serial/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
par="$box/parallel"
e2e_manual_decomposition "$par" 3 11 2 3 2
(cd "$par" && decomposePar > log.decomposePar 2>&1 \
    && mpirun --allow-run-as-root --oversubscribe -np 3 pisoFoam -parallel > log.pisoFoam 2>&1 \
    && reconstructPar -time 0.0002 > log.reconstructPar 2>&1) \
    || { tail -n 20 "$par"/log.*; e2e_fail "the decomposed run failed"; }

results=()
for t in 0.0001 0.0002; do
    r="$(python3 "$E2E_ROOT/tests/e2e/check_fields.py" "$box/serial" "$t" 2000 2>&1)" \
        || e2e_fail "serial, t = $t: $r"
    results+=("t = $t: $r")
done
r="$(python3 "$E2E_ROOT/tests/e2e/check_fields.py" "$par" 0.0002 2000 --reference "$box/serial" 2>&1)" \
    || e2e_fail "decomposed on 3, reconstructed: $r"
results+=("decomposed: $r")

touch "$box/serial/case.foam"
cat > "$E2E_TMP/fields.py" <<'PY'
import sys
from paraview.simple import OpenFOAMReader, UpdatePipeline
r = OpenFOAMReader(FileName=sys.argv[1])
r.MeshRegions = ["internalMesh"]
r.UpdatePipelineInformation()
r.UpdatePipeline(0.0002)
names = set(r.CellData.keys())
want = {"fiberNumberDensity", "fiberVolumeFraction", "fiberOrientation", "fiberVelocity"}
missing = want - names
print(("FAIL: missing " + ", ".join(sorted(missing))) if missing else "PASS: " + ", ".join(sorted(want)))
PY
e2e_pvbatch "$E2E_TMP/pvbatch.log" "$E2E_TMP/fields.py" "$box/serial/case.foam" || true
grep -q "^PASS: " "$E2E_TMP/pvbatch.log" \
    || { cat "$E2E_TMP/pvbatch.log"; e2e_fail "ParaView does not show the fibre fields"; }
e2e_pass "${results[*]}; ParaView shows the four fields"
