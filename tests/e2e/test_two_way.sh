#!/usr/bin/env bash
# End-to-end test of two-way coupling (coupling twoWay; and the fvOption fiberForceSource)
# under pisoFoam, with FIBERFOAM_CHECK_SPREADING=1 (every deposit logs the adjointness of
# the spreading and the cellPoint interpolation on a test field, and the deposited total
# against the segments').
#   - A graded box (blockMesh simpleGrading (3 0.4 2), 12^3 cells, walls), 3 fibres settling
#     (one in the middle, one beside a wall, one in a corner), 3 steps: at every deposit
#     <interpolate(u), F> = <u, spread(F)> and sum(cells) = sum(segments) to 1e-12 relative.
#   - The same on 2 ranks (simple (2 1 1): the middle fibre across the split): both to 1e-12,
#     and fiberForce (reconstructed) equal to serial to 1e-10 of its largest component at
#     every step.
#   - Cyclic in x (grading in y and z), a fibre across the cyclic pair: serial and on 2 ranks
#     (the cyclic pair split between them) to 1e-12.
#   - oneWay (the default) registers and writes no force field.
#   - The set-ups that would silently be one-way, each an error naming the fix: twoWay
#     without fvOptions (pisoFoam) and under icoFoam (no fvOptions); a fiberForceSource
#     with a oneWay cloud; two clouds on one field; twoWay with flow frozen; a misspelled
#     value.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/two_way_case.sh"
e2e_init two_way
e2e_need pisoFoam icoFoam blockMesh decomposePar reconstructPar mpirun python3
export LD_LIBRARY_PATH="${FIBERFOAM_BUILD_DIR:-$E2E_ROOT/build}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
compare="$E2E_ROOT/tests/e2e/compare_fiber_force.py"
cd "$E2E_TMP"

# checks_below LOG COUNT: at least COUNT check lines, every value <= 1e-12
checks_below() {
    local lines
    lines="$(tw_checks "$1")"
    [ "$(echo "$lines" | grep -c .)" -ge "$2" ] || e2e_fail "$1: fewer than $2 spreading checks"
    echo "$lines" | python3 -c '
import sys
worst = [0.0, 0.0]
for line in sys.stdin:
    a, t = map(float, line.split())
    worst = [max(worst[0], a), max(worst[1], t)]
print("adjointness %.2e, total %.2e" % tuple(worst))
sys.exit(0 if max(worst) <= 1e-12 else 1)' || e2e_fail "$1: a spreading check above 1e-12"
}

walls='fibers
{
    middle   { centre (0.002 0.002 0.002);    direction (1 0.3 0.2); }
    nearWall { centre (0.0006 0.0002 0.002);  direction (0 0 1); }
    corner   { centre (0.0036 0.0036 0.0003); direction (1 1 0); }
}'
tw_case graded 12 0.004 "(3 0.4 2)" wall
tw_control graded 0.003 0.001 1 "$walls" "coupling twoWay;"
tw_fvoptions graded
(cd graded && blockMesh > log.blockMesh 2>&1) || e2e_fail "blockMesh"
(cd graded && FIBERFOAM_CHECK_SPREADING=1 pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 graded/log.pisoFoam; e2e_fail "graded box: pisoFoam failed"; }
echo "graded box, serial: $(checks_below graded/log.pisoFoam 3)"
[ -f graded/0.003/fiberForce ] && [ -f graded/0.003/fiberForceCoeff ] \
    || e2e_fail "graded box: fiberForce or fiberForceCoeff not written at 0.003"

cp -r graded graded2 && rm -rf graded2/0.00* graded2/postProcessing
(cd graded2 && decomposePar > log.decomposePar 2>&1 \
    && FIBERFOAM_CHECK_SPREADING=1 mpirun --allow-run-as-root --oversubscribe -np 2 \
        pisoFoam -parallel > log.pisoFoam 2>&1 \
    && reconstructPar > log.reconstructPar 2>&1) \
    || { tail -n 20 graded2/log.pisoFoam; e2e_fail "graded box: 2 ranks failed"; }
echo "graded box, 2 ranks: $(checks_below graded2/log.pisoFoam 3)"
for t in 0.001 0.002 0.003; do
    r="$(python3 "$compare" graded/$t/fiberForce graded2/$t/fiberForce)" \
        || e2e_fail "fiberForce at $t not comparable"
    echo "  fiberForce at $t, 2 ranks against serial: $r (difference / largest component, largest)"
    python3 -c "import sys; sys.exit(0 if float('${r%% *}') <= 1e-10 else 1)" \
        || e2e_fail "fiberForce at $t: 2 ranks differ from serial by $r"
done

tw_case cyclic 12 0.004 "(1 0.4 2)" cyclic
tw_control cyclic 0.003 0.001 1 'fibers
{
    across { centre (0.0001 0.002 0.002);  direction (1 0.2 0.1); }
    corner { centre (0.0038 0.0036 0.0004); direction (1 0 1); }
}' "coupling twoWay;"
tw_fvoptions cyclic
(cd cyclic && blockMesh > log.blockMesh 2>&1 \
    && FIBERFOAM_CHECK_SPREADING=1 pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 cyclic/log.pisoFoam; e2e_fail "cyclic box: pisoFoam failed"; }
echo "cyclic box, serial: $(checks_below cyclic/log.pisoFoam 3)"
(cd cyclic && rm -rf 0.00* && decomposePar > log.decomposePar 2>&1 \
    && FIBERFOAM_CHECK_SPREADING=1 mpirun --allow-run-as-root --oversubscribe -np 2 \
        pisoFoam -parallel > log.parallel 2>&1) \
    || { tail -n 20 cyclic/log.parallel; e2e_fail "cyclic box: 2 ranks failed"; }
echo "cyclic box, 2 ranks: $(checks_below cyclic/log.parallel 3)"

# oneWay: nothing registered, nothing written
one="oneway"
cp -r graded "$one" && rm -rf "$one"/0.00* "$one"/postProcessing "$one"/processor* "$one"/constant/fvOptions
tw_control "$one" 0.002 0.001 1 "$walls" ""
(cd "$one" && pisoFoam > log.pisoFoam 2>&1) || e2e_fail "oneWay: pisoFoam failed"
[ ! -e "$one/0.002/fiberForce" ] || e2e_fail "oneWay wrote fiberForce"

# expect_error NAME SOLVER TEXT...: the run in NAME fails and its log holds every TEXT
expect_error() {
    local name="$1" solver="$2" text
    shift 2
    set +e
    (cd "$name" && "$solver" > log.run 2>&1)
    local rc=$?
    set -e
    [ "$rc" -ne 0 ] || e2e_fail "$name: $solver exited 0"
    for text in "$@"; do
        grep -qF -- "$text" "$name/log.run" \
            || { grep -A8 "FATAL" "$name/log.run" | head -n 12; e2e_fail "$name: no '$text' in the error"; }
    done
    echo "$name: refused ($(grep -A1 "FATAL" "$name/log.run" | tail -n 1 | cut -c1-110)...)"
}
fresh() { cp -r graded "$1" && rm -rf "$1"/0.00* "$1"/postProcessing "$1"/processor*; }

fresh noOption && rm noOption/constant/fvOptions
expect_error noOption pisoFoam "coupling twoWay, but nothing read the force fiberForce" \
    "type            fiberForceSource;" "icoFoam has no fvOptions"
fresh ico
expect_error ico icoFoam "coupling twoWay, but nothing read the force fiberForce"
fresh oneWayOption && tw_control oneWayOption 0.003 0.001 1 "$walls" ""
expect_error oneWayOption pisoFoam "no fiberCloud deposits the force 'fiberForce'" \
    "Set 'coupling twoWay;'"
fresh twoClouds && python3 - twoClouds/system/controlDict <<'PY'
import sys
p = sys.argv[1]
t = open(p).read()
i, j = t.index("    fibers\n    {"), t.rindex("}")
open(p, "w").write(t[:j] + t[i:j].replace("    fibers\n", "    more\n", 1) + "}\n")
PY
expect_error twoClouds pisoFoam "fiberCloud more: coupling twoWay deposits the force into 'fiberForce', which fiberCloud fibers deposits into" \
    "forceField fiberForce2;"
fresh frozen && tw_control frozen 0.003 0.001 1 "$walls" "coupling twoWay; flow frozen;"
expect_error frozen pisoFoam "Entry 'coupling' = twoWay" "a frozen flow cannot feel the fibres"
fresh misspelt && tw_control misspelt 0.003 0.001 1 "$walls" "coupling twoway;"
expect_error misspelt pisoFoam "Entry 'coupling' = twoway" "oneWay or twoWay"
fresh oneWaySelf && tw_control oneWaySelf 0.003 0.001 1 "$walls" "selfInteraction uncorrected;"
expect_error oneWaySelf pisoFoam "Entry 'selfInteraction' = uncorrected" "only with coupling twoWay"
fresh selfMisspelt && tw_control selfMisspelt 0.003 0.001 1 "$walls" "coupling twoWay; selfInteraction yes;"
expect_error selfMisspelt pisoFoam "Entry 'selfInteraction' = yes" "corrected or uncorrected"
fresh paperSelf && tw_control paperSelf 0.003 0.001 1 "$walls" "coupling twoWay; hydrodynamics segments;"
expect_error paperSelf pisoFoam "needs hydrodynamics slenderBody" "selfInteraction uncorrected;"

e2e_pass "spreading adjoint and conservative to 1e-12 (graded walls, cyclic; serial and 2 ranks), 2 ranks = serial to 1e-10, six silent one-way set-ups and three wrong selfInteraction set-ups refused"
