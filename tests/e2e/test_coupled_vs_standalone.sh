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

# The log names the limits that bind under the selected (implicit) scheme, and what the
# explicit scheme's bending limit would be.
limits="$(grep -F "bending implicit: no bending time-step limit" "$case/log.pisoFoam" || true)"
case "$limits" in
    *"the explicit scheme's would be"*"sub-steps are set by the flow strain"*) ;;
    *) e2e_fail "log.pisoFoam does not name the implicit scheme's limits: '$limits'" ;;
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

# The extrapolated time integration, selected in the dictionary, reaches the core: the
# function object says so and its fibre equals the standalone runner's with the same scene
# setting (validate.py carries timeIntegration over).
ext="$E2E_TMP/shearBox/rigidExtrapolated"
cp -r "$E2E_TMP/shearBox/rigid" "$ext"
(cd "$ext" && ./Allclean > /dev/null)
e2e_add_entry "$ext/system/fiberCloud" "timeIntegration extrapolated;"
if ! "$ext/Allrun" -test > "$E2E_TMP/AllrunExtrapolated.log" 2>&1; then
    tail -n 30 "$E2E_TMP/AllrunExtrapolated.log"
    e2e_fail "rigid/Allrun -test with timeIntegration extrapolated failed"
fi
grep -q "time integration extrapolated" "$ext/log.pisoFoam" \
    || e2e_fail "log.pisoFoam does not report the extrapolated time integration"
grep -q 'time_integration = "extrapolated"' "$ext/validation/output/scene.toml" \
    || e2e_fail "the standalone scene of validate.py does not carry timeIntegration"
ext_line="$(grep -E '^(PASS|FAIL): coupled vs standalone' "$ext/log.validate" || true)"
case "$ext_line" in
    PASS:*) ;;
    *) e2e_fail "extrapolated: ${ext_line#FAIL: }" ;;
esac
e2e_pass "pisoFoam run; ${line#PASS: }; a 0.1 % faster standalone shear is detected (${perturbed#FAIL: coupled vs standalone end-to-end vector: }); timeIntegration extrapolated: ${ext_line#PASS: }"
