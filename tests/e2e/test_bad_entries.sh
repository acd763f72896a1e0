#!/usr/bin/env bash
# End-to-end test 3: a mistake in the fibre dictionary stops the run with a
# non-zero exit code and a message that names the entry and the value. Also: a
# library that cannot be loaded (OpenFOAM itself only warns and runs on without the
# function object) stops Allrun.
. "$(dirname "$0")/common.sh"
e2e_init bad_entries
e2e_need pisoFoam simpleFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases

# name | case | text in system/fiberCloud | replaced by | text expected in the log
checks=(
    "negative diameter|rigid|diameter        7.8e-6;|diameter        -7.8e-6;|Entry 'diameter' = -7.8e-06"
    "unknown inertialDrag word|rigid|rhoInf          \$density;|rhoInf \$density; inertialDrag sometimes;|Entry 'inertialDrag' = sometimes"
    "unknown bending word|rigid|rhoInf          \$density;|rhoInf \$density; bending semi;|Entry 'bending' = semi"
    "unknown timeIntegration word|rigid|rhoInf          \$density;|rhoInf \$density; timeIntegration RK4;|Entry 'timeIntegration' = RK4"
    "unknown hydrodynamics word|rigid|hydrodynamics   segments;|hydrodynamics   slender;|Entry 'hydrodynamics' = slender"
    "negative initial curvature|rigid|direction   (1 0 0);|direction   (1 0 0); initialCurvatureRadius -1;|initialCurvatureRadius"
    "unknown flow word|rigid|rhoInf          \$density;|rhoInf \$density; flow thawed;|Entry 'flow' = thawed"
    "zero segments|rigid|segments        10;|segments        0;|Entry 'segments' = 0"
    "zero direction vector|rigid|direction   (1 0 0);|direction   (0 0 0);|Entry 'direction'"
    "simpleFoam without fiberDeltaT|rigidSimpleFoam|fiberDeltaT     0.05;||'fiberDeltaT"
    "library that does not exist|rigid|(fiberFoam)|(\"libnoSuchFiberLibrary.so\")|Unknown function type fiberCloud"
    "misspelled segments|rigid|segments        10;|segmnets        10;|Unknown entry 'segmnets' in fiberProperties (did you mean 'segments'?)"
    "misspelled youngsModulus|rigid|youngsModulus   2e9;|youngsModulsu   2e9;|Unknown entry 'youngsModulsu' in fiberProperties (did you mean 'youngsModulus'?)"
    "misspelled inertialDrag|rigid|rhoInf          \$density;|rhoInf \$density; inertialDarg on;|Unknown entry 'inertialDarg' in the fiberCloud dictionary fibers (did you mean 'inertialDrag'?)"
    "misspelled curvatureRadius|rigid|direction   (1 0 0);|direction (1 0 0); curvatureRaduis 0.1;|Unknown entry 'curvatureRaduis' in fibre 'rigid' of 'fibers' (did you mean 'curvatureRadius'?)"
    "unknown entry in generate|rigid|rhoInf          \$density;|rhoInf \$density; generate { number 2; sead 3; }|Unknown entry 'sead' in 'generate' (did you mean 'seed'?)"
    "fiberDeltaT with pisoFoam|rigid|rhoInf          \$density;|rhoInf \$density; fiberDeltaT 0.05;|'fiberDeltaT' in"
    "fibre outside the mesh (beyond the walls in y; x and z are periodic)|rigid|centre      (0 0 0);|centre      (0 1 0);|Fibre 0 ('rigid') is placed outside the mesh"
    "direction with a huge component|rigid|direction   (1 0 0);|direction   (1e200 0 0); length 1e300; curvatureRadius 0;|derived quantities are finite"
    "segments beyond the limit|rigid|segments        10;|segments        1000000000;|Entry 'segments' = 1000000000"
    "misspelled timeStart in fieldAverage|rigid|rhoInf          \$density;|rhoInf \$density; fields (orientation); fieldAverage { timeStrat 0.5; }|Unknown entry 'timeStrat' in 'fieldAverage' (did you mean 'timeStart'?)"
    "unknown field to average|rigid|rhoInf          \$density;|rhoInf \$density; fieldAverage { fields (orientation numberdensity); }|Entry 'fields' = numberdensity"
    "fieldAverage with nothing to average|rigid|rhoInf          \$density;|rhoInf \$density; fieldAverage { timeStart 0.5; }|Nothing to average in"
    "fieldAverage not a dictionary|rigid|rhoInf          \$density;|rhoInf \$density; fields (velocity); fieldAverage yes;|Entry 'fieldAverage' = (not a dictionary)"
)

failures=()
n=0
for check in "${checks[@]}"; do
    IFS='|' read -r name base old new expected <<< "$check"
    n=$((n + 1))
    dir="$E2E_TMP/shearBox/bad$n"
    cp -r "$E2E_TMP/shearBox/$base" "$dir"
    e2e_replace "$dir/system/fiberCloud" "$old" "$new"
    app="$(foamDictionary -entry application -value "$dir/system/controlDict")"
    set +e
    "$dir/Allrun" -test > "$dir/Allrun.log" 2>&1
    rc=$?
    set -e
    log="$dir/log.$app"
    if [ "$rc" -eq 0 ]; then
        echo "$name: the run succeeded (exit 0)"
        failures+=("$name: not rejected")
    elif [ ! -f "$log" ]; then
        echo "$name: Allrun failed before $app ran:"; tail -n 10 "$dir/Allrun.log"
        failures+=("$name: failed before $app")
    elif ! grep -qF -- "$expected" "$log"; then
        echo "$name: $app failed but its log lacks '$expected':"; grep -A6 "FATAL" "$log" | head -n 12
        failures+=("$name: message lacks '$expected'")
    else
        echo "$name: rejected, exit $rc, $app says:"
        grep -F -- "$expected" "$log" | head -n 2 | sed 's/^/    /'
    fi
done

[ "${#failures[@]}" -eq 0 ] || e2e_fail "${failures[*]}"
e2e_pass "$n bad entries each stopped the run with a message naming the entry (or, for the library, OpenFOAM's warning)"
