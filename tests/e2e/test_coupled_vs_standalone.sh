#!/usr/bin/env bash
# End-to-end test 1: the tutorial shearBox/rigid runs in OpenFOAM (pisoFoam, test
# mode: 45 s, past the first flip of the fibre at 38 s) and the fibre trajectory written by
# the fiberCloud function object equals the standalone runner's in the same analytic
# shear within 1e-6 of the fibre length (validation/validate.py explains the
# tolerance). The comparison is also shown to fail when the standalone fibre sees
# a shear rate 0.1 % too high.
. "$(dirname "$0")/common.sh"
e2e_init coupled_vs_standalone
e2e_need pisoFoam blockMesh postProcess foamDictionary python3 cargo
e2e_copy_cases
case="$E2E_TMP/shearBox/rigid"

if ! "$case/Allrun" -test > "$E2E_TMP/Allrun.log" 2>&1; then
    tail -n 30 "$E2E_TMP/Allrun.log"
    e2e_fail "rigid/Allrun -test failed (see $E2E_TMP/Allrun.log)"
fi
cat "$E2E_TMP/Allrun.log"
line="$(grep -E '^(PASS|FAIL): coupled vs standalone' "$case/log.validate" || true)"
[ -n "$line" ] || e2e_fail "no coupled-vs-standalone verdict in $case/log.validate"
case "$line" in
    PASS:*) ;;
    *) e2e_fail "${line#FAIL: }" ;;
esac

# The same comparison against a standalone fibre in a 0.1 % faster shear must fail.
set +e
(cd "$case" && validation/validate.py --test --shear-rate-factor 1.001) > "$E2E_TMP/perturbed.log" 2>&1
rc=$?
set -e
cat "$E2E_TMP/perturbed.log"
perturbed="$(grep -E '^(PASS|FAIL): coupled vs standalone' "$E2E_TMP/perturbed.log" || true)"
if [ "$rc" -eq 0 ] || [ "${perturbed#FAIL}" = "$perturbed" ]; then
    e2e_fail "the comparison did not detect a 0.1 % shear-rate difference: $perturbed"
fi
e2e_pass "pisoFoam run; ${line#PASS: }; a 0.1 % faster standalone shear is detected (${perturbed#FAIL: coupled vs standalone end-to-end vector: })"
