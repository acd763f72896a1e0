#!/usr/bin/env bash
# End-to-end test: shearBox/rigid decomposed into 2 subdomains by its own
# system/decomposeParDict (method simple, split at x = 0 across the fibre: its
# segments lie on both processors) and run with mpirun -np 2 pisoFoam -parallel
# for 40 s (through the flip at 37 s), with `flow frozen;` so that the flow
# solver's own parallel round-off (pisoFoam on 2 ranks changes U differently at
# round-off level) does not enter. Clouds in binary, so that restarts start from
# the exact state.
# - The fibre trajectory equals the serial run's to 1e-10 of the fibre length.
#   The fibre turns about its centre on the split, so its middle segment (its
#   owner's) crosses from one processor to the other: the fibre is handed over
#   during the run (the function object's count is checked).
# - reconstructPar brings the cloud (its 10 segments) back into the last time
#   folder.
# - Restart of the decomposed case at t = 20 equals the uninterrupted decomposed
#   run to 1e-10; restart of the reconstructed case at t = 20 (serial) too.
# - ParaView's reader (pvbatch) opens the decomposed and the reconstructed cloud.
. "$(dirname "$0")/common.sh"
e2e_init parallel
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3 pvbatch xvfb-run
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

for mode in serial parallel; do
    dir="$E2E_TMP/shearBox/$mode"
    e2e_rigid_case "$dir" 40
    e2e_add_entry "$dir/system/fiberCloud" "flow            frozen;"
    e2e_prepare "$dir" "$mode"
    foamDictionary -entry writeFormat -set binary "$dir/system/controlDict" > /dev/null
done

(cd "$E2E_TMP/shearBox/serial" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$E2E_TMP/shearBox/serial/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
par="$E2E_TMP/shearBox/parallel"
(cd "$par" && decomposePar > log.decomposePar 2>&1) \
    || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar (method simple) failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
(cd "$par" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the function object did not run in parallel"
handed="$(sed -n 's/.*fibres handed to another processor \([0-9][0-9]*\).*/\1/p' "$par/log.pisoFoam" | tail -n 1)"
[ "${handed:-0}" -gt 0 ] \
    || e2e_fail "the fibre was never handed to the other processor (count '${handed:-none}'): the test does not cover a change of owner"

# Both processors hold segments of the fibre at the start
n0="$(sed -n 's/^\([0-9][0-9]*\)$/\1/p' "$par/processor0/0/lagrangian/fibers/positions" | head -n 1)"
n1="$(sed -n 's/^\([0-9][0-9]*\)$/\1/p' "$par/processor1/0/lagrangian/fibers/positions" | head -n 1)"
[ "${n0:-0}" -gt 0 ] && [ "${n1:-0}" -gt 0 ] \
    || e2e_fail "the split does not cut the fibre: processor0 holds ${n0:-0}, processor1 ${n1:-0} of its segments"

(cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) \
    || { tail -n 20 "$par/log.reconstructPar"; e2e_fail "reconstructPar failed"; }
nRec="$(sed -n 's/^\([0-9][0-9]*\)$/\1/p' "$par/40/lagrangian/fibers/positions" 2>/dev/null | head -n 1)"
[ "${nRec:-0}" = 10 ] || e2e_fail "reconstructed cloud at t = 40 holds ${nRec:-no} segments, expected 10"

result="$(python3 "$E2E_ROOT/tests/e2e/compare_series.py" "$E2E_TMP/shearBox" serial parallel 2>&1)" || e2e_fail "comparing the series: $result"
read -r err turn rows <<< "$result"
python3 -c "import sys; sys.exit(0 if $err <= 1e-10 and $turn > 0.5 else 1)" \
    || e2e_fail "parallel vs serial: max |e_par - e_ser| / L = $err (tolerance 1e-10), largest |e_y|/L $turn (must exceed 0.5)"
# Restarts at t = 20: of the decomposed case (mpirun), and of the case
# reconstructed at t = 20 (serial); each against the uninterrupted decomposed run
for kind in decomposed reconstructed; do
    dir="$E2E_TMP/shearBox/restart_$kind"
    mkdir -p "$dir"
    cp -r "$par/constant" "$par/system" "$par/VTK" "$dir/"
    for p in "$par"/processor*; do
        mkdir -p "$dir/$(basename "$p")"
        cp -r "$p/constant" "$p/20" "$dir/$(basename "$p")/"
    done
    foamDictionary -entry startTime -set 20 "$dir/system/controlDict" > /dev/null
    if [ "$kind" = decomposed ]; then
        (cd "$dir" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
            || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "restart of the decomposed case failed"; }
    else
        (cd "$dir" && reconstructPar -time 20 > log.reconstructPar 2>&1 && rm -rf processor*) \
            || { tail -n 20 "$dir/log.reconstructPar"; e2e_fail "reconstructPar -time 20 failed"; }
        (cd "$dir" && pisoFoam > log.pisoFoam 2>&1) \
            || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "serial restart of the reconstructed case failed"; }
    fi
    grep -q "restored 1 of 1 fibres" "$dir/log.pisoFoam" \
        || e2e_fail "$kind restart: the fibre was not restored from the cloud at t = 20"
    result="$(python3 "$E2E_ROOT/tests/e2e/compare_restart.py" "$par" "$dir" 20 390 2>&1)" || e2e_fail "$kind restart: comparing the series: $result"
    read -r rerr rrows <<< "$result"
    python3 -c "import sys; sys.exit(0 if $rerr <= 1e-10 else 1)" \
        || e2e_fail "$kind restart at t = 20 vs the uninterrupted decomposed run: max difference / L = $rerr (tolerance 1e-10)"
    eval "err_$kind=\$rerr"
done

# ParaView: the decomposed cloud (processor folders) and the reconstructed one
for kind in decomposed reconstructed; do
    flag=()
    [ "$kind" = decomposed ] && flag=(--decomposed)
    dir="$par"
    [ "$kind" = reconstructed ] && dir="$E2E_TMP/shearBox/restart_reconstructed"
    rc=0
    e2e_pvbatch "$E2E_TMP/pvbatch_$kind.log" "$E2E_ROOT/tests/paraview/checkCase.py" --case "$dir" \
        --cloud fibers --segments 10 --fibres 1 "${flag[@]}" || rc=$?
    line="$(grep -E '^(PASS|FAIL): ' "$E2E_TMP/pvbatch_$kind.log" | tail -n 1)"
    if [ "$rc" -ne 0 ] || [ "${line#PASS}" = "$line" ]; then
        cat "$E2E_TMP/pvbatch_$kind.log"
        e2e_fail "ParaView on the $kind case: pvbatch exit $rc: ${line:-no verdict}"
    fi
done

e2e_pass "2 ranks (simple split at x = 0: $n0 and $n1 segments; fibre handed over $handed times) vs serial: max |e_par - e_ser| / L = $err over $rows rows (tolerance 1e-10); reconstructPar: $nRec segments at t = 40; restart at t = 20 vs uninterrupted: decomposed $err_decomposed, reconstructed (serial) $err_reconstructed (tolerance 1e-10); ParaView opens the decomposed and the reconstructed cloud"
