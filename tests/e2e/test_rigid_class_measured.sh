#!/usr/bin/env bash
# End-to-end test: the orbit class of the tutorial shearBox/rigid is a measurement.
# The case carries the paper's U-shaped imperfection (R_u = 100 L), so its check
# "class rigid" fails when the fibre is soft enough to bend:
#   soft:          youngsModulus 2e8 (10 times softer, mu_bar = 1157 instead of 116),
#                  the case otherwise as it is: rigid/Allrun -test must stop at the
#                  class check, the classifier measuring springy (r_min < 0.95);
#   soft straight: the same soft fibre without the imperfection (the case as it was
#                  before): nothing seeds the buckling, the fibre turns as a rod and
#                  the check passes (class rigid), which is why the case needs the
#                  imperfection.
# Both run the tutorial's test mode (45 s, past the flip at 37 s) side by side on two
# cores: about 1.5 minutes. Then, briefly (2 steps): a fibre with segments of
# l/d = 2.5 runs, and the function object's log warns that Cox's fit is extrapolated.
# Last, the period check of validation/validate.py (full runs only) on one orbit of the
# case's fibre from the standalone runner (a few seconds): it passes against the
# model's rigid-chain period of the case (N = 10, R_u = 100 L) and fails against that
# of N = 11 and, for the same fibre without the imperfection, against the arc's.
. "$(dirname "$0")/common.sh"
e2e_init rigid_class_measured
e2e_need pisoFoam blockMesh postProcess foamDictionary python3 cargo
e2e_copy_cases
boxes="$E2E_TMP/shearBox"

for c in soft softStraight thick; do
    cp -r "$boxes/rigid" "$boxes/$c"
done
for c in soft softStraight; do
    e2e_replace "$boxes/$c/system/fiberCloud" "youngsModulus   2e9;" "youngsModulus   2e8;"
done
e2e_replace "$boxes/softStraight/system/fiberCloud" \
    "        curvatureRadius 0.14;       // m, R_u = 100 L: the unstressed (and initial) arc
" ""
e2e_replace "$boxes/softStraight/system/fiberCloud" \
    "        bendPlaneNormal (0 0 1);    // the arc lies in the flow-gradient (x-y) plane
" ""

rc_soft=0 rc_straight=0
"$boxes/soft/Allrun" -test > "$E2E_TMP/soft.log" 2>&1 & pid_soft=$!
"$boxes/softStraight/Allrun" -test > "$E2E_TMP/softStraight.log" 2>&1 & pid_straight=$!
wait "$pid_soft" || rc_soft=$?
wait "$pid_straight" || rc_straight=$?

failed=()
measured=()
for c in soft softStraight; do
    echo "---- $c ----"
    tail -n 12 "$E2E_TMP/$c.log"
    orbit="$boxes/$c/validation/output/orbit.txt"
    got="$(sed -n 's/^class: //p' "$orbit" 2>/dev/null || true)"
    rmin="$(awk '$1 == "r_min" {print $2}' "$orbit" 2>/dev/null || true)"
    measured+=("$c: ${got:-no class} (r_min ${rmin:-?})")
    eval "$c=\${got:-none}"
done
# The soft fibre with the imperfection: the run gets as far as the class check
# (the trajectory and restart checks pass) and that check fails, measuring springy.
if [ "$rc_soft" -eq 0 ]; then
    failed+=("soft: rigid/Allrun -test passed its class check with a fibre 10 times softer")
elif ! grep -q '^FAIL: orbit class springy (expected rigid)' "$boxes/soft/log.classifyOrbit" 2>/dev/null; then
    failed+=("soft: Allrun failed (exit $rc_soft), but not at the class check with springy ($E2E_TMP/soft.log)")
fi
grep -q '^PASS: coupled vs standalone' "$boxes/soft/log.validate" 2>/dev/null \
    || failed+=("soft: no PASS of the trajectory check before the class check")
# Without the imperfection the same soft fibre passes as rigid.
if [ "$rc_straight" -ne 0 ] || [ "$softStraight" != rigid ]; then
    failed+=("softStraight: expected the class check to pass (rigid), got '$softStraight' (exit $rc_straight)")
fi

# Segments of l/d = 2.5 (d = 56 um, soft so that the sub-steps stay few): the
# function object warns in the solver log; the soft fibre (l/d = 18) has no warning.
thick="$boxes/thick"
e2e_replace "$thick/system/fiberCloud" "diameter        7.8e-6;" "diameter        5.6e-5;"
e2e_replace "$thick/system/fiberCloud" "youngsModulus   2e9;" "youngsModulus   2e5;"
set +e
(
    cd "$thick"
    . ../shearBoxFunctions
    loadFoamEnvironment
    useFiberfoamLibrary
    prepareShearBox > log.prepare
    printf 'endTime 0.1;\n' > system/testMode
    runApplication pisoFoam
)
rc_thick=$?
set -e
warning="1 of 1 fibres have segments with an aspect ratio l/d below 3"
if [ "$rc_thick" -ne 0 ]; then
    failed+=("thick: pisoFoam failed (exit $rc_thick; $thick/log.pisoFoam)")
elif ! grep -qF "$warning" "$thick/log.pisoFoam"; then
    failed+=("thick: no warning '$warning' in $thick/log.pisoFoam")
else
    grep -B2 -A3 -F "$warning" "$thick/log.pisoFoam" | head -n 8
fi
if grep -qF "aspect ratio l/d below" "$boxes/soft/log.pisoFoam" 2>/dev/null; then
    failed+=("soft: a warning about l/d for segments of l/d = 18")
fi

# The period check on one orbit of the standalone runner (the case's fibre and
# flow, dt and output every 0.05 s as in the case).
periods="$E2E_TMP/periods"
mkdir -p "$periods"
for shape in arc straight; do
    {
        printf '[fluid]\nviscosity = 1.0\ndensity = 1000.0\n[flow]\ntype = "shear"\nshear_rate = 4.69\n'
        printf '[physics]\nhydrodynamics = "segments"\n'   # as the case
        printf '[time]\ndt = 0.05\nend = 160.0\nwrite_interval = 0.05\n'
        printf '[[fiber]]\nsegments = 10\nlength = 1.4e-3\ndiameter = 7.8e-6\ndensity = 1380.0\nyoungs_modulus = 2e9\n'
        [ "$shape" = arc ] && printf 'curvature_radius = 0.14\nbend_plane_normal = [0.0, 0.0, 1.0]\n'
    } > "$periods/$shape.toml"
    (cd "$E2E_ROOT" && cargo run --release --quiet -p fiberfoam-cli -- \
        run "$periods/$shape.toml" --out "$periods/$shape") > "$periods/$shape.log" 2>&1 \
        || failed+=("standalone run of the $shape fibre failed ($periods/$shape.log)")
done
period_check="$(python3 - "$boxes" "$periods" <<'PY' 2>&1
import os, sys
boxes, periods = sys.argv[1:]
sys.path[:0] = [os.path.join(boxes, "tools"), os.path.join(boxes, "rigid", "validation")]
import fiberSeries, rigidChain, validate
chain = lambda n, r: rigidChain.rigid_chain_period(n, 1.4e-3, 7.8e-6, 4.69, 1.0, r)
t = {}
for shape in ("arc", "straight"):
    rows = fiberSeries.standalone_series(os.path.join(periods, shape, "fibers.csv"))[0]
    t[shape] = validate.period_from_crossings(fiberSeries.zero_crossings(rows))
cases = [("arc vs the arc of N = 10", t["arc"], chain(10, 0.14), True),
         ("arc vs the arc of N = 11", t["arc"], chain(11, 0.14), False),
         ("straight vs the arc of N = 10", t["straight"], chain(10, 0.14), False),
         ("straight vs the straight chain of N = 10", t["straight"], chain(10, None), True)]
wrong = []
for name, period, reference, expect in cases:
    passes, departure = validate.period_matches(period, reference)
    print(f"{name}: T = {period:.4f} s, T_chain = {reference:.4f} s, T/T_chain - 1 = {departure:.2e}:"
          f" {'passes' if passes else 'fails'}")
    if passes != expect:
        wrong.append(name)
print("ok" if not wrong else "WRONG: " + ", ".join(wrong))
PY
)" || true
echo "$period_check"
[ "$(echo "$period_check" | tail -n 1)" = ok ] \
    || failed+=("the period check does not tell the cases apart: $(echo "$period_check" | tail -n 1)")

join() {
    local out="" item
    for item in "$@"; do out="${out:+$out; }$item"; done
    echo "$out"
}
[ "${#failed[@]}" -eq 0 ] || e2e_fail "$(join "${failed[@]}") [measured: $(join "${measured[@]}")]"
e2e_pass "the rigid case's class check fails for a 10 times softer fibre ($(join "${measured[@]}")); segments of l/d = 2.5 are warned about in the solver log; the period check passes for the case's fibre ($(echo "$period_check" | head -n 1 | sed 's/.*T\/T_chain - 1 = //; s/:.*//')) and fails for N = 11 or without the imperfection"
