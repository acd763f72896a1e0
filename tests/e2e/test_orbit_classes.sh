#!/usr/bin/env bash
# End-to-end test: the three fibres of Andric et al. (2013), Table 1, run in OpenFOAM
# (pisoFoam, the tutorials' test modes: each runs just past the fibre's flip, restarts
# through the flip writing every step) and tutorials/shearBox/tools/classifyOrbit.py
# classifies each orbit from the fibre shapes of those frames:
#   shearBox/rigid      (L = 1.40 mm, U with R_u = 100 L)  -> rigid
#   shearBox/springy    (L = 2.42 mm, U with R_u = 100 L)  -> springy
#   shearBox/snakeLike  (L = 3.23 mm, U with R_u = 1e4 L)  -> snake-like
# The rule and its thresholds are in classifyOrbit.py. rigid and springy run side by
# side (two cores), then snakeLike: about 2.5 minutes.
. "$(dirname "$0")/common.sh"
e2e_init orbit_classes
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
src="$E2E_ROOT/tutorials/shearBox"
for c in springy snakeLike; do
    mkdir -p "$E2E_TMP/shearBox/$c"
    (cd "$src/$c" && tar cf - --exclude=polyMesh --exclude=testMode --exclude=output \
        Allrun Allclean 0.orig constant system) | (cd "$E2E_TMP/shearBox/$c" && tar xf -)
done

run_case() {
    "$E2E_TMP/shearBox/$1/Allrun" -test > "$E2E_TMP/$1.log" 2>&1
}

rc_rigid=0 rc_springy=0 rc_snake=0
run_case rigid & pid_rigid=$!
run_case springy & pid_springy=$!
wait "$pid_rigid" || rc_rigid=$?
wait "$pid_springy" || rc_springy=$?
run_case snakeLike || rc_snake=$?

summary=()
failed=()
for entry in "rigid:rigid:$rc_rigid" "springy:springy:$rc_springy" "snakeLike:snake-like:$rc_snake"; do
    IFS=: read -r c expect rc <<< "$entry"
    orbit="$E2E_TMP/shearBox/$c/validation/output/orbit.txt"
    echo "---- $c (exit $rc) ----"
    tail -n 14 "$E2E_TMP/$c.log"
    got="$(sed -n 's/^class: //p' "$orbit" 2>/dev/null || true)"
    rmin="$(awk '$1 == "r_min" {print $2}' "$orbit" 2>/dev/null || true)"
    kmax="$(awk '$1 == "K_max" {print $2}' "$orbit" 2>/dev/null || true)"
    nsign="$(awk '$1 == "n_sign" {print $2}' "$orbit" 2>/dev/null || true)"
    summary+=("$c: ${got:-no class} (r_min ${rmin:-?}, K_max ${kmax:-?}, n_sign ${nsign:-?})")
    if [ "$rc" -ne 0 ] || [ "$got" != "$expect" ]; then
        failed+=("$c: expected $expect, got '${got:-nothing}' (Allrun exit $rc, $E2E_TMP/$c.log)")
    fi
done

# The rule tells the classes apart: the rigid fibre's frames are not springy.
if [ -f "$E2E_TMP/shearBox/rigid/validation/output/flip/VTK/fibers/fibers.vtp.series" ]; then
    set +e
    python3 "$src/tools/classifyOrbit.py" "$E2E_TMP/shearBox/rigid/validation/output/flip" \
        --expect springy > "$E2E_TMP/negative.log" 2>&1
    rc=$?
    set -e
    grep -q '^FAIL: orbit class rigid (expected springy)' "$E2E_TMP/negative.log" && [ "$rc" -eq 1 ] \
        || failed+=("classifyOrbit.py --expect springy on the rigid fibre did not fail (exit $rc)")
fi

join() {
    local out="" item
    for item in "$@"; do out="${out:+$out; }$item"; done
    echo "$out"
}
if [ "${#failed[@]}" -gt 0 ]; then
    e2e_fail "$(join "${failed[@]}")"
fi
e2e_pass "$(join "${summary[@]}")"
