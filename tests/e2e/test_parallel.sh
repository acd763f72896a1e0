#!/usr/bin/env bash
# End-to-end test: shearBox/rigid decomposed into 2 subdomains by its own
# system/decomposeParDict (method simple, split at x = 0 across the fibre: its
# segments lie on both processors) and run with mpirun -np 2 pisoFoam -parallel
# for 40 s (through the flip at 37 s), with `flow frozen;` so that the flow
# solver's own parallel round-off (pisoFoam on 2 ranks changes U differently at
# round-off level) does not enter. The fibre trajectory equals the serial run's
# to 1e-10 of the fibre length; reconstructPar brings the cloud (its 10 segments)
# back into the last time folder.
. "$(dirname "$0")/common.sh"
e2e_init parallel
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

for mode in serial parallel; do
    dir="$E2E_TMP/shearBox/$mode"
    cp -r "$E2E_TMP/shearBox/rigid" "$dir"
    printf 'endTime 40;\n' > "$dir/system/testMode"
    python3 - "$dir/system/fiberCloud" <<'PY' || e2e_fail "cannot edit system/fiberCloud"
import sys
path = sys.argv[1]
text = open(path).read()
old = "    rhoInf          $density;\n"
if text.count(old) != 1:
    sys.exit(f"rhoInf line found {text.count(old)} times in {path}")
open(path, "w").write(text.replace(old, old + "    flow            frozen;\n"))
PY
    (cd "$dir" && prepareShearBox > log.prepare 2>&1) || e2e_fail "$mode: preparing the case failed"
done

(cd "$E2E_TMP/shearBox/serial" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$E2E_TMP/shearBox/serial/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
par="$E2E_TMP/shearBox/parallel"
(cd "$par" && decomposePar > log.decomposePar 2>&1) \
    || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar (method simple) failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
(cd "$par" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the function object did not run in parallel"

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
e2e_pass "2 ranks (simple split at x = 0: $n0 and $n1 segments) vs serial: max |e_par - e_ser| / L = $err over $rows rows (tolerance 1e-10); reconstructPar: $nRec segments at t = 40"
