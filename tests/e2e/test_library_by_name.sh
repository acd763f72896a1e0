#!/usr/bin/env bash
# End-to-end test: a case loads the function object by its name, as any OpenFOAM
# library, once tools/build-adapter.sh has installed it: shearBox/rigid with
# libs (fiberFoam); and with libs ("libfiberFoam.so");, pisoFoam started with
# nothing of this checkout on LD_LIBRARY_PATH, runs its fibres (5 steps).
. "$(dirname "$0")/common.sh"
e2e_init library_by_name
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment

built="${FIBERFOAM_BUILD_DIR:-$E2E_ROOT/build}/libfiberFoam.so"
installed="${FIBERFOAM_INSTALL_DIR:-${FOAM_USER_LIBBIN:-/usr/local/lib}}/libfiberFoam.so"
[ -f "$built" ] || e2e_fail "no $built: run tools/build-adapter.sh"
[ -f "$installed" ] || e2e_fail "tools/build-adapter.sh installed no $installed (not writable?)"
cmp -s "$built" "$installed" \
    || e2e_fail "$installed is not this checkout's build $built: run tools/build-adapter.sh"

forms=()
for libs in '(fiberFoam)' '("libfiberFoam.so")'; do
    dir="$E2E_TMP/shearBox/case$((${#forms[@]} + 1))"
    e2e_rigid_case "$dir" 0.25
    # The tutorial's own form is libs (fiberFoam);
    [ "$libs" = '(fiberFoam)' ] || e2e_replace "$dir/system/fiberCloud" "(fiberFoam);" "$libs;"
    grep -qF "libs            $libs;" "$dir/system/fiberCloud" || e2e_fail "libs $libs not in system/fiberCloud"
    e2e_prepare "$dir" "libs $libs"
    # Nothing of this checkout on the library path: OpenFOAM finds it by name
    (cd "$dir" && env -u LD_LIBRARY_PATH pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "libs $libs: pisoFoam failed"; }
    if grep -q "Unknown function type fiberCloud" "$dir/log.pisoFoam"; then
        e2e_fail "libs $libs: OpenFOAM did not find the library ('Unknown function type fiberCloud')"
    fi
    (cd "$dir" && checkFiberCloudRan log.pisoFoam) || e2e_fail "libs $libs: the fibres did not run"
    forms+=("$libs")
done
e2e_pass "libs ${forms[0]} and libs ${forms[1]} load the installed $installed; the fibres ran"
