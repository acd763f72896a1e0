#!/usr/bin/env bash
# End-to-end test: with `writeFormat binary` in system/controlDict the lagrangian
# cloud of shearBox/rigid is written in binary (its field files say so), and a run
# restarted from the binary cloud at t = 10 s follows the uninterrupted run to 20 s
# (pisoFoam) to 1e-10 of the fibre length.
. "$(dirname "$0")/common.sh"
e2e_init binary_restart
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

full="$E2E_TMP/shearBox/full"
e2e_rigid_case "$full" 20
# The shear is written (ASCII, read by tools/shearField.py) before the switch to binary
e2e_prepare "$full"
foamDictionary -entry writeFormat -set binary "$full/system/controlDict" > /dev/null
(cd "$full" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$full/log.pisoFoam"; e2e_fail "pisoFoam failed"; }

for f in positions fiberId velocity orientation; do
    grep -q "format *binary;" "$full/10/lagrangian/fibers/$f" \
        || e2e_fail "10/lagrangian/fibers/$f is not written in binary: $(grep -m1 format "$full/10/lagrangian/fibers/$f")"
done

restart="$E2E_TMP/shearBox/restart"
mkdir -p "$restart"
cp -r "$full/constant" "$full/system" "$full/10" "$restart/"
foamDictionary -entry startTime -set 10 "$restart/system/controlDict" > /dev/null
(cd "$restart" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$restart/log.pisoFoam"; e2e_fail "the restart failed"; }
grep -q "restored 1 of 1 fibres" "$restart/log.pisoFoam" || e2e_fail "the restart did not restore the fibre from the binary cloud"

result="$(python3 "$E2E_ROOT/tests/e2e/compare_restart.py" "$full" "$restart" 10 190 2>&1)" || e2e_fail "comparing the series: $result"
read -r err rows <<< "$result"
python3 -c "import sys; sys.exit(0 if $err <= 1e-10 else 1)" \
    || e2e_fail "restart from the binary cloud vs uninterrupted: max difference / L = $err (tolerance 1e-10)"
e2e_pass "cloud written in binary; restart from it at t = 10 follows the uninterrupted run: max difference / L = $err over $rows steps (tolerance 1e-10)"
