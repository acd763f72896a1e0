#!/usr/bin/env bash
# End-to-end test: `flow frozen;` in the exact steady shear of shearBox/rigid
# (pisoFoam, 40 s, 800 steps, through the flip at 37 s). The flow does not change, so the fibre trajectory
# with the flow frozen (the start time's U copied before pisoFoam's first step,
# grad(U) and the point interpolations built once) equals the one with the flow
# live (rebuilt every step, as pisoFoam changes U at round-off level) to 1e-10
# of the fibre length;
# the frozen run builds its flow structures once, the live run once per step.
. "$(dirname "$0")/common.sh"
e2e_init flow_frozen
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

steps=800
for flow in live frozen; do
    dir="$E2E_TMP/shearBox/$flow"
    e2e_rigid_case "$dir" 40
    if [ "$flow" = frozen ]; then
        e2e_add_entry "$dir/system/fiberCloud" "flow            frozen;"
    fi
    e2e_prepare "$dir" "$flow"
    (cd "$dir" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "$flow: pisoFoam failed"; }
    grep -F "cost per segment-step" "$dir/log.pisoFoam" || e2e_fail "$flow: no cost line in the log"
done
grep -q "^    flow frozen" "$E2E_TMP/shearBox/frozen/log.pisoFoam" || e2e_fail "the frozen run does not log 'flow frozen'"

# Mesh-wide and local builds (for the segments' tetrahedra alone) together
builds() {
    sed -n 's/.* in \([0-9][0-9]*\) mesh-wide and \([0-9][0-9]*\) local builds.*/\1 \2/p' "$1" \
        | tail -n 1 | awk '{ print $1 + $2 }'
}
liveBuilds="$(builds "$E2E_TMP/shearBox/live/log.pisoFoam")"
frozenBuilds="$(builds "$E2E_TMP/shearBox/frozen/log.pisoFoam")"
[ "$frozenBuilds" = 1 ] || e2e_fail "frozen flow: $frozenBuilds builds of the flow structures, expected 1"
[ "$liveBuilds" = "$steps" ] || e2e_fail "live flow: $liveBuilds builds, expected one per step ($steps)"

result="$(python3 "$E2E_ROOT/tests/e2e/compare_series.py" "$E2E_TMP/shearBox" live frozen 2>&1)" || e2e_fail "comparing the series: $result"
read -r err turn rows <<< "$result"
python3 -c "import sys; sys.exit(0 if $err <= 1e-10 and $turn > 0.5 else 1)" \
    || e2e_fail "frozen vs live: max |e_frozen - e_live| / L = $err (tolerance 1e-10), largest |e_y|/L $turn (must exceed 0.5: the fibre flipped)"
e2e_pass "frozen vs live end-to-end vector: max difference / L = $err over $rows rows (tolerance 1e-10; |e_y|/L reached $turn); flow structures built $frozenBuilds time(s) frozen, $liveBuilds live"
