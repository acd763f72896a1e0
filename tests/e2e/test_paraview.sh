#!/usr/bin/env bash
# End-to-end test 2: ParaView (pvbatch, headless) opens the tutorial shearBox/rigid
# after a test-mode run with its OpenFOAM reader (regions internalMesh and
# lagrangian/fibers): the cloud has one point per segment (10) at every time, the
# segment centres span what the fibre's shape (an arc of R_u = 100 L) gives of the
# end-to-end vector the function object wrote (9/10 for a straight fibre), and
# the VTK series has one polyline per fibre at every write time.
. "$(dirname "$0")/common.sh"
e2e_init paraview
e2e_need pisoFoam blockMesh postProcess foamDictionary python3 pvbatch xvfb-run
e2e_copy_cases
case="$E2E_TMP/shearBox/rigid"

if ! "$case/Allrun" -test > "$E2E_TMP/Allrun.log" 2>&1; then
    tail -n 30 "$E2E_TMP/Allrun.log"
    e2e_fail "rigid/Allrun -test failed (see $E2E_TMP/Allrun.log)"
fi
segments="$(foamDictionary -entry functions.fibers.fiberProperties.segments -value "$case/system/controlDict")"
length="$(foamDictionary -entry functions.fibers.fiberProperties.length -value "$case/system/controlDict")"
# The fibre's unstressed arc (the U-shaped imperfection), if it has one.
shape=()
if foamDictionary -entry functions.fibers.fiberProperties -keywords "$case/system/controlDict" \
        | grep -qx curvatureRadius; then
    shape=(--curvature-radius "$(foamDictionary -entry functions.fibers.fiberProperties.curvatureRadius \
        -value "$case/system/controlDict")")
fi
rc=0
e2e_pvbatch "$E2E_TMP/pvbatch.log" "$E2E_ROOT/tests/paraview/checkCase.py" --case "$case" \
    --cloud fibers --segments "$segments" --fibres 1 --length "$length" "${shape[@]}" || rc=$?
cat "$E2E_TMP/pvbatch.log"
line="$(grep -E '^(PASS|FAIL): ' "$E2E_TMP/pvbatch.log" | tail -n 1)"
if [ "$rc" -ne 0 ] || [ "${line#PASS}" = "$line" ]; then
    e2e_fail "pvbatch exit $rc: ${line:-no verdict}"
fi
e2e_pass "${line#PASS: }"
