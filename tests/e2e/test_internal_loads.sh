#!/usr/bin/env bash
# End-to-end test: the tension and bending moment in the cloud and the series.
# The rigid shear box (pisoFoam, a fibre held in an arc of R_u = 100 L in
# shear, turning: tension and compression as it turns) to t = 10, serial and on
# 2 processors that cut the fibre (simple split in x): the cloud's per-segment
# values are the centre means of joint values that vanish at the free ends, the
# series' maxTension and maxBendingMoment are the largest of those joints, the
# elastoviscous number is the tutorial's 116 (8 pi eta gamma L^4 / (E I c)),
# the log lists it per property set, and the decomposed run writes the serial
# run's values.
. "$(dirname "$0")/common.sh"
e2e_init internal_loads
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

for mode in serial parallel; do
    dir="$E2E_TMP/shearBox/$mode"
    e2e_rigid_case "$dir" 10
    e2e_add_entry "$dir/system/fiberCloud" "flow            frozen;"
    e2e_prepare "$dir" "$mode"
done
ser="$E2E_TMP/shearBox/serial"
par="$E2E_TMP/shearBox/parallel"
(cd "$ser" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$ser/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
(cd "$ser" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the fibres did not run"
(cd "$par" && decomposePar > log.decomposePar 2>&1) \
    || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
(cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) \
    || { tail -n 20 "$par/log.reconstructPar"; e2e_fail "reconstructPar failed"; }

result="$(python3 "$E2E_ROOT/tests/e2e/check_internal_loads.py" "$ser" 10 --mu-bar 115.7 2>&1)" \
    || { echo "$result"; e2e_fail "serial: $(echo "$result" | tail -n 1)"; }
echo "$result"
result="$(python3 "$E2E_ROOT/tests/e2e/check_internal_loads.py" "$par" 10 --reference "$ser" 2>&1)" \
    || { echo "$result"; e2e_fail "decomposed: $(echo "$result" | tail -n 1)"; }
echo "$result"

# The log: the coefficient per unit strain rate at the start, the measured
# value at the write times, once per property set.
start="$(grep -c "elastoviscous number of the 1 fibres of length 0.0014 m.* s times the strain rate" "$ser/log.pisoFoam" || true)"
[ "$start" = 1 ] || e2e_fail "the log gives the elastoviscous number per unit strain rate $start times (expected once)"
measured="$(sed -n 's/.*elastoviscous number of the 1 fibres of length 0.0014 m, diameter 7.8e-06 m, Young.s modulus 2000000000 Pa: \([0-9.e+-]*\)$/\1/p' "$ser/log.pisoFoam" | tail -n 1)"
lines="$(grep -c "elastoviscous number of the 1 fibres of length 0.0014 m, .*Pa: [0-9.e+-]*$" "$ser/log.pisoFoam" || true)"
[ "$lines" = 1 ] || e2e_fail "the log gives the measured elastoviscous number $lines times for the one write time"
python3 -c "import sys; sys.exit(0 if abs(float('${measured:-0}') - 115.7) < 0.6 else 1)" \
    || e2e_fail "the log's elastoviscous number at the write time is '${measured:-none}', expected 115.7"
e2e_pass "tension and bending moment consistent between cloud and series, decomposed = serial, mu_bar ${measured}"
