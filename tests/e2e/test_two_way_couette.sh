#!/usr/bin/env bash
# End-to-end test: the momentum balance of a two-way Couette flow with fibres, the tutorial
# tutorials/couette/suspension (./Allrun -test in a copy): 200 rigid fibres in a plane Couette
# flow, two-way (semi-implicit, corrected drag), pisoFoam to t = 0.35 s. Its validation:
#   - over t = 0.1 to 0.35 s the mean wall shear stress increase over mu 2U/H equals the mean of
#     the fibres' particle stress sum(S_xy)/V within 1 % (docs/two-way.md: 0.65 %);
#   - the 200 fibres raise the wall stress by at least 1 % (14.8 % measured);
#   - the relative viscosity's increase is at least that of dilute slender-body theory for the
#     fibres on their Jeffery orbits with the model's stresslet, less 1 % (measured 1.25 times
#     it: the suspension is semi-dilute; with selfInteraction uncorrected 0.80, which fails).
. "$(dirname "$0")/common.sh"
e2e_init two_way_couette
e2e_need pisoFoam blockMesh python3
mkdir -p "$E2E_TMP/tutorials/shearBox" "$E2E_TMP/tutorials/couette"
cp "$E2E_ROOT/tutorials/shearBox/shearBoxFunctions" "$E2E_TMP/tutorials/shearBox/"
cp -r "$E2E_ROOT/tutorials/couette/suspension" "$E2E_TMP/tutorials/couette/"
cp -r "$E2E_ROOT/tutorials/tools" "$E2E_TMP/tutorials/tools"
case="$E2E_TMP/tutorials/couette/suspension"
(cd "$case" && ./Allclean && ./Allrun -test) > "$E2E_TMP/log.Allrun" 2>&1 \
    || { tail -n 20 "$E2E_TMP/log.Allrun"; e2e_fail "the tutorial's Allrun -test failed"; }
cat "$case/validation/output/balance.txt"
e2e_pass "two-way Couette: the wall shear stress increase equals the fibres' volume-averaged particle stress within 1 %, the viscosity at least dilute theory's on Jeffery orbits"
