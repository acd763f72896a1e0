#!/usr/bin/env bash
# End-to-end test: a restart whose lagrangian/<cloud>/ fields are missing,
# truncated or inconsistent with the dictionary stops pisoFoam with a non-zero
# exit status and a FatalIOError naming the field (OpenFOAM v1912 turns a
# FatalError thrown while it loads a function object into a warning and runs on
# without the fibres; a FatalIOError stops it). A good restart of the same case
# runs on.
. "$(dirname "$0")/common.sh"
e2e_init bad_restart
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
base="$E2E_TMP/shearBox/rigid"

# A short first run that writes its cloud at t = 1 s.
(
    set -euo pipefail
    cd "$base"
    . ../shearBoxFunctions
    loadFoamEnvironment
    useFiberfoamLibrary
    cleanShearBox
    printf 'endTime 1;\n' > system/testMode
    foamDictionary -entry writeInterval -set 1 system/controlDict > /dev/null
    prepareShearBox
    runApplication pisoFoam
) > "$E2E_TMP/first.log" 2>&1 || { tail -n 30 "$E2E_TMP/first.log"; e2e_fail "the first run failed"; }
[ -f "$base/1/lagrangian/fibers/fiberId" ] || e2e_fail "the first run wrote no cloud at t = 1"

# name | shell command run in the copied case | text expected in log.pisoFoam ("" = must run)
checks=(
    "good restart|true|"
    "fiberId missing|rm 1/lagrangian/fibers/fiberId|no field 'fiberId'"
    "velocity missing|rm 1/lagrangian/fibers/velocity|no field 'velocity'"
    "unwrappedCentre missing (cyclic patches)|rm 1/lagrangian/fibers/unwrappedCentre|no field 'unwrappedCentre'"
    "orientation truncated|python3 -c \"import sys; p='1/lagrangian/fibers/orientation'; t=open(p).read(); open(p,'w').write(t[:len(t)//2])\"|orientation"
    "cloud folder without fields|rm -rf 1/lagrangian/fibers/* 1/uniform/lagrangian|has no field 'fiberId'"
    "lagrangian folder removed, its restart properties left|rm -rf 1/lagrangian|its folder \"1/lagrangian/fibers\" does not exist: none of its fibres can be restored"
    "segments unlike the dictionary|foamDictionary -entry functions/fibers/fiberProperties/segments -set 8 system/controlDict > /dev/null|fibre 0 (rigid) had segments 10 in the run that wrote it; the dictionary gives 8"
)

failures=()
n=0
for check in "${checks[@]}"; do
    IFS='|' read -r name command expected <<< "$check"
    n=$((n + 1))
    dir="$E2E_TMP/shearBox/restart$n"
    cp -r "$base" "$dir"
    set +e
    (
        set -euo pipefail
        cd "$dir"
        . ../shearBoxFunctions
        loadFoamEnvironment
        useFiberfoamLibrary
        rm -f log.pisoFoam
        eval "$command"
        foamDictionary -entry endTime -set 1.5 system/controlDict > /dev/null
        foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
        pisoFoam > log.pisoFoam 2>&1
    )
    rc=$?
    set -e
    log="$dir/log.pisoFoam"
    if [ -z "$expected" ]; then
        if [ "$rc" -ne 0 ] || ! grep -q "restored 1 of 1 fibres" "$log"; then
            echo "$name: the restart did not run on (exit $rc):"; tail -n 15 "$log"
            failures+=("$name: failed")
        else
            echo "$name: restored and ran on"
        fi
    elif [ "$rc" -eq 0 ]; then
        echo "$name: the run succeeded (exit 0):"; grep -i -A3 "warning\|restored" "$log" | head -n 8
        failures+=("$name: not rejected")
    elif ! grep -qF -- "$expected" "$log"; then
        echo "$name: exit $rc but the log lacks '$expected':"; grep -A8 "FATAL" "$log" | head -n 12
        failures+=("$name: message lacks '$expected'")
    else
        echo "$name: stopped, exit $rc:"
        grep -F -- "$expected" "$log" | head -n 2 | sed 's/^/    /'
    fi
done

[ "${#failures[@]}" -eq 0 ] || e2e_fail "${failures[*]}"
e2e_pass "$((n - 1)) bad restarts each stopped pisoFoam naming the field; a good restart ran on"
