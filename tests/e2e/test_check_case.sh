#!/usr/bin/env bash
# End-to-end test: tools/check-case says whether a case will run its fibres,
# before it is run: shearBox/rigid and rigidSimpleFoam will (the library found
# where tools/build-adapter.sh installed it); a library that does not exist, a
# misspelt type (fibreCloud: OpenFOAM only warns and runs without fibres), no
# rhoInf, no fibres, and simpleFoam without fiberDeltaT will not, each named.
# rigidSimpleFoam as a case of the frozen-flow tracker (application
# uncoupledFiberFoam, no fiberDeltaT) will; with a fiberDeltaT other than deltaT
# it will not.
. "$(dirname "$0")/common.sh"
e2e_init check_case
e2e_need foamDictionary
e2e_copy_cases
box="$E2E_TMP/shearBox"
check="$E2E_ROOT/tools/check-case"

# The tracker's case: simpleFoam's schemes (steadyState), no fiberDeltaT
tracker="$box/tracker"
cp -r "$box/rigidSimpleFoam" "$tracker"
e2e_replace "$tracker/system/fiberCloud" "fiberDeltaT     0.05;" "// no fiberDeltaT"
e2e_replace "$tracker/system/controlDict" "application     simpleFoam;" "application     uncoupledFiberFoam;"
trackerDeltaT="$box/tracker_fiberDeltaT"
cp -r "$box/rigidSimpleFoam" "$trackerDeltaT"
e2e_replace "$trackerDeltaT/system/controlDict" "application     simpleFoam;" "application     uncoupledFiberFoam;"

for c in rigid rigidSimpleFoam tracker; do
    out="$("$check" "$box/$c" 2>&1)" || e2e_fail "$c: check-case says the fibres will not run: $out"
    [ "$(printf '%s\n' "$out" | tail -n 1)" = "fibres will run" ] || e2e_fail "$c: last line '$(printf '%s\n' "$out" | tail -n 1)'"
done

# name | case | text replaced in system/fiberCloud | by | expected in the output
checks=(
    "library missing|rigid|(fiberFoam)|(noSuchFiberLibrary)|no libfiberFoam.so found"
    "misspelt type|rigid|fiberCloud;|fibreCloud;|is not 'fiberCloud'"
    "no rhoInf|rigid|rhoInf          \$density;|// no rhoInf|no rhoInf"
    "no fiberDeltaT under simpleFoam|rigidSimpleFoam|fiberDeltaT     0.05;|// no fiberDeltaT|there is no fiberDeltaT"
)
said=()
if out="$("$check" "$trackerDeltaT" 2>&1)"; then
    e2e_fail "fiberDeltaT under the tracker: check-case says the fibres will run"
fi
printf '%s\n' "$out" | grep -qF -- "fiberDeltaT 0.05 under uncoupledFiberFoam" \
    || e2e_fail "fiberDeltaT under the tracker: the output lacks 'fiberDeltaT 0.05 under uncoupledFiberFoam': $out"
said+=("fiberDeltaT under the tracker")
for c in "${checks[@]}"; do
    IFS='|' read -r name base old new expected <<< "$c"
    dir="$box/${name// /_}"
    cp -r "$box/$base" "$dir"
    e2e_replace "$dir/system/fiberCloud" "$old" "$new"
    if out="$("$check" "$dir" 2>&1)"; then
        e2e_fail "$name: check-case says the fibres will run"
    fi
    printf '%s\n' "$out" | grep -qF -- "$expected" || e2e_fail "$name: the output lacks '$expected': $out"
    said+=("$name")
done
e2e_pass "the tutorials and a tracker case will run; refused, each named: ${said[*]}"
