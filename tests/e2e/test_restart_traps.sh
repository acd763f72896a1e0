#!/usr/bin/env bash
# End-to-end test: the restart traps of a copied or edited case, each run or
# refused with the fix named, the earlier output unchanged (shearBox/rigid, one
# fibre, runs of 0.25 s):
# - by default the start time folder is left alone: no cloud is written into 0/;
# - a copied case whose 0/ holds the initial cloud of an earlier run (the
#   tutorials write it: writeAtStart yes) is placed from its dictionary, here
#   with a second fibre added;
# - a restart at t = 1 with a fibre added, or with the fibre's centre moved,
#   is refused naming the difference and the fix (restart no; / restart yes;),
#   and leaves 1/ as it was;
# - restart yes restores the moved fibre from the cloud and says what it
#   overrode; restart no places it from the dictionary, whatever 1/ holds,
#   and so does a case whose 1/ holds only uniform/lagrangian;
# - restart yes without a cloud is refused.
. "$(dirname "$0")/common.sh"
e2e_init restart_traps
e2e_need pisoFoam blockMesh postProcess foamDictionary python3 sha256sum
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
two_fibres="fibers { rigid { centre (0 0 0); direction (1 0 0); } second { centre (0 0.002 0); direction (1 0 0); } }"

folder_sum() { (cd "$1" && find . -type f | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -c1-16); }

# The first run, to t = 1, with the default writeAtStart no
first="$box/first"
e2e_rigid_case "$first" 1
e2e_replace "$first/system/fiberCloud" "    writeAtStart    yes;"$'\n' ""
sed -i "s/^writeInterval .*/writeInterval   1;/" "$first/system/controlDict"
e2e_prepare "$first" first
before0="$(folder_sum "$first/0")"
(cd "$first" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$first/log.pisoFoam"; e2e_fail "the first run failed"; }
[ -d "$first/1/lagrangian/fibers" ] || e2e_fail "the first run wrote no cloud at t = 1"
[ -e "$first/0/lagrangian" ] || [ -e "$first/0/uniform" ] \
    && e2e_fail "the first run wrote into its start folder 0/ (writeAtStart no)"
[ "$(folder_sum "$first/0")" = "$before0" ] || e2e_fail "the first run changed its start folder 0/"

# A case from the first one, starting at START with the fibres of FIBERS
# (a 'fibers' dictionary), ENTRY added to the function object
derived() { # NAME START [ENTRY] [FIBERS]
    local dir="$box/$1"
    mkdir -p "$dir"
    cp -r "$first/constant" "$first/system" "$dir/"
    cp -r "$first/$2" "$dir/"
    [ "$2" = 0 ] || cp -r "$first/0" "$dir/"
    sed -i "s/^startTime .*/startTime       $2;/" "$dir/system/controlDict"
    printf 'endTime %s;\n' "$(python3 -c "print($2 + 0.25)")" > "$dir/system/testMode"
    [ -n "${3:-}" ] && e2e_add_entry "$dir/system/fiberCloud" "$3"
    if [ -n "${4:-}" ]; then
        e2e_replace_fibers "$dir/system/fiberCloud" "$4"
    fi
    echo "$dir"
}
runs() { # DIR EXPECTED...: pisoFoam succeeds and its log holds each EXPECTED
    local dir="$1"
    shift
    (cd "$dir" && pisoFoam > log.pisoFoam 2>&1) \
        || { grep -A6 FATAL "$dir/log.pisoFoam" | head; e2e_fail "$(basename "$dir"): pisoFoam failed"; }
    local e
    for e in "$@"; do
        grep -qF -- "$e" "$dir/log.pisoFoam" || e2e_fail "$(basename "$dir"): the log lacks '$e'"
    done
}
refused() { # DIR FOLDER EXPECTED...: pisoFoam stops, each EXPECTED in its log, FOLDER unchanged
    local dir="$1" folder="$2"
    shift 2
    local sum
    sum="$(folder_sum "$dir/$folder")"
    if (cd "$dir" && pisoFoam > log.pisoFoam 2>&1); then
        e2e_fail "$(basename "$dir"): pisoFoam ran; expected it to stop"
    fi
    local e
    for e in "$@"; do
        grep -qF -- "$e" "$dir/log.pisoFoam" \
            || { grep -A8 FATAL "$dir/log.pisoFoam" | head; e2e_fail "$(basename "$dir"): the message lacks '$e'"; }
    done
    [ "$(folder_sum "$dir/$folder")" = "$sum" ] || e2e_fail "$(basename "$dir"): the refused run changed $folder/"
    said+=("$(basename "$dir"): $(grep -m1 -A1 'FATAL IO ERROR' "$dir/log.pisoFoam" | tail -n 1 | cut -c1-150)")
}
said=()

# A copied case whose 0/ holds an earlier run's initial cloud
copied="$box/copied"
e2e_rigid_case "$copied" 0.25
e2e_prepare "$copied" copied
(cd "$copied" && pisoFoam > log.first 2>&1) || e2e_fail "copied: the earlier run failed"
[ -d "$copied/0/lagrangian/fibers" ] || e2e_fail "copied: writeAtStart yes wrote no cloud into 0/"
rm -rf "$copied"/0.* "$copied"/[1-9]* "$copied/postProcessing"
e2e_replace_fibers "$copied/system/fiberCloud" "$two_fibres"
runs "$copied" "holds the initial state an earlier run wrote" "placed 2 fibres"

# Restarts at t = 1 that disagree with the dictionary
refused "$(derived added 1 "" "$two_fibres")" 1 \
    "the run that wrote it had 1 fibres; the dictionary defines 2" "restart no;"
moved="fibers { rigid { centre (0 0.001 0); direction (1 0 0); } }"
refused "$(derived moved 1 "" "$moved")" 1 \
    "the dictionary places 1 of the 1 fibres elsewhere" "its centre moved by 0.001" "restart yes;" "restart no;"
runs "$(derived moved_yes 1 "restart         yes;" "$moved")" \
    "restored 1 of 1 fibres" "the cloud's fibres override the placement of the dictionary"
dir="$(derived moved_no 1 "restart         no;" "$moved")"
sum1="$(folder_sum "$dir/1")"
runs "$dir" "restart no: the fibres are placed from the dictionary" "placed 1 fibres"
[ "$(folder_sum "$dir/1")" = "$sum1" ] || e2e_fail "moved_no: the run changed its start folder 1/"
dir="$(derived only_uniform 1 "restart         no;")"
rm -rf "$dir/1/lagrangian"
runs "$dir" "placed 1 fibres"
refused "$(derived yes_without_cloud 0 "restart         yes;")" 0 \
    "restart yes;, but the start time folder holds no cloud"

e2e_pass "start folder left alone by default; a copied case's initial cloud ignored (2 fibres placed); ${said[*]}; restart yes restores and names what it overrode; restart no places from the dictionary"
