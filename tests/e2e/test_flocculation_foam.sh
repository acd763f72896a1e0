#!/usr/bin/env bash
# End-to-end test: the tutorial tutorials/flocculation/pisoFoam (./Allrun -test in a copy): 500
# fibres at the crowding number N = 60 in pisoFoam's shear box (cyclic in x and z, moving walls
# in y), contacts frictionless and with friction, 1 strain unit each, one way. Its floc measure
# (the runner's, validation/flocMeasure.py, on the function object's polylines) checks what
# must hold whatever the physics: every measure finite, the touching pairs it finds equal to
# the adapter's count in the solver's log at every write, and no gap below -1e-3 d.
. "$(dirname "$0")/common.sh"
e2e_init flocculation_foam
e2e_need blockMesh postProcess pisoFoam foamDictionary python3
# The case is assembled from shearBox/rigid's files and runs the runner's scripts: copy both
# tutorials (without run output)
mkdir -p "$E2E_TMP/tutorials"
(cd "$E2E_ROOT/tutorials" && tar cf - --exclude=run --exclude=output --exclude='log.*' \
    --exclude=polyMesh --exclude=testMode shearBox/shearBoxFunctions shearBox/tools shearBox/rigid flocculation) \
    | (cd "$E2E_TMP/tutorials" && tar xf -)
case="$E2E_TMP/tutorials/flocculation/pisoFoam"
(cd "$case" && ./Allrun -test) > "$E2E_TMP/log.Allrun" 2>&1 \
    || { tail -n 20 "$E2E_TMP/log.Allrun"; e2e_fail "the tutorial's Allrun -test failed"; }
grep -q "^PASS" "$case/log.flocMeasure" || e2e_fail "no PASS in the floc measure's log"
tail -n 4 "$case/output/flocs.txt"
e2e_pass "both pisoFoam runs finish, the floc measure is finite, its touching pairs are the adapter's, no gap below -1e-3 d"
