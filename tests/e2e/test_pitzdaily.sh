#!/usr/bin/env bash
# End-to-end test: the pitzDaily tutorial as a user runs it (./Allrun):
# OpenFOAM's own pitzDaily converged by simpleFoam, 100 fibres injected at the inlet
# and tracked by uncoupledFiberFoam for 0.06 s with stochastic dispersion and
# rebounding walls; its validation checks the budget (injected = in the channel +
# escaped, through the outlet or the inlet only), that some reach the outlet and some
# are caught behind the step; then the picture under pvbatch.
. "$(dirname "$0")/common.sh"
e2e_init pitzdaily
e2e_need simpleFoam blockMesh foamListTimes python3 pvbatch xvfb-run
e2e_copy_cases
mkdir -p "$E2E_TMP/pitzDaily"
cp -r "$E2E_ROOT/tutorials/tools" "$E2E_TMP/tools"    # the pictures' shared parts
(cd "$E2E_ROOT/tutorials/pitzDaily" && tar cf - --exclude=flow --exclude=fibres --exclude=output \
    Allrun Allclean system validation) | (cd "$E2E_TMP/pitzDaily" && tar xf -)
out="$(cd "$E2E_TMP/pitzDaily" && ./Allrun 2>&1)" || { echo "$out" | tail -n 30; e2e_fail "./Allrun failed"; }
budget="$(echo "$out" | grep -m1 "injected .* = in the channel" || true)"
echo "$out" | grep -q "validate.py: PASS" || e2e_fail "the validation did not pass: $budget"
[ -s "$E2E_TMP/pitzDaily/validation/output/pitzDaily.png" ] || e2e_fail "no picture"
log="$E2E_TMP/pitzDaily/fibres/log.uncoupledFiberFoam"
grep -q "fibres left the mesh in this run: .*outlet" "$log" || e2e_fail "the log's end does not count the escapes per patch"
e2e_pass "$budget; picture written"
