#!/usr/bin/env bash
# End-to-end test: fibres at walls. 20 fibres at 45 degrees, 0.55 mm below the
# shear box's top wall (type wall), turn into it in the shear (pisoFoam, flow
# frozen, to t = 2):
# - by default (walls rebound) none leaves, the log counts the contacts with
#   the top wall, and no segment's capsule is inside a wall (1e-6 d) after any
#   of the 40 steps (every step written); 2 processors give the serial run's
#   fibres;
# - with patchInteraction { top { type stick; } } fibres stick: each holds its
#   touching segment in place from one write time to the next, also across a
#   restart; the log counts them;
# - a patch name that matches nothing, and an interaction on a cyclic patch,
#   are refused naming the entry.
. "$(dirname "$0")/common.sh"
e2e_init walls
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"

make_case() { # DIR [ENTRY]
    e2e_rigid_case "$1" 2
    sed -i "s/^writeInterval .*/writeInterval   0.5;/" "$1/system/controlDict"
    e2e_add_entry "$1/system/fiberCloud" "flow            frozen;"
    [ -z "${2:-}" ] || e2e_add_entry "$1/system/fiberCloud" "$2"
    e2e_replace_fibers "$1/system/fiberCloud" "generate
{
    number      20;
    seed        4;
    box         ((-0.004 0.00445 -0.004) (0.004 0.00445 0.004));
    direction   (-1 1 0);
}"
    e2e_prepare "$1" "$(basename "$1")"
}
run() { # DIR
    (cd "$1" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$1/log.pisoFoam"; e2e_fail "$(basename "$1"): pisoFoam failed"; }
    (cd "$1" && checkFiberCloudRan log.pisoFoam) || e2e_fail "$(basename "$1"): the fibres did not run"
}
check() { # NAME ARGS...
    local name="$1"
    shift
    result="$(python3 "$E2E_ROOT/tests/e2e/check_walls.py" "$@" 2>&1)" || e2e_fail "$name: $result"
    echo "$name: $result"
}

# Rebound (the default at walls), serial and on 2 processors
reb="$box/rebound"
make_case "$reb"
# Every step written: the capsules are checked after every step
sed -i "s/^writeInterval .*/writeInterval   0.05;/" "$reb/system/controlDict"
run "$reb"
[ ! -e "$reb/postProcessing/fibers/0/escaped.dat" ] \
    || e2e_fail "rebound: fibres left the mesh: $(grep -v '^#' "$reb/postProcessing/fibers/0/escaped.dat" | head -n 3)"
grep -q "patch interaction: top rebound (e 1, mu 0) bottom rebound (e 1, mu 0)" "$reb/log.pisoFoam" \
    || e2e_fail "rebound: the log does not give the walls' default interaction: $(grep -m1 'patch interaction' "$reb/log.pisoFoam")"
contacts="$(sed -n 's/.*: \([0-9][0-9]*\) segment contacts with walls in this run (top \([0-9]*\)).*/\2/p' "$reb/log.pisoFoam")"
[ "${contacts:-0}" -gt 0 ] || e2e_fail "rebound: no contact with the top wall counted ($(grep -m1 'contacts with walls in this run' "$reb/log.pisoFoam"))"
check rebound "$reb" $(cd "$reb" && ls -d [0-9]* | grep -E '^[0-9.]+$' | grep -v '^0$' | sort -g)
par="$box/rebound2"
make_case "$par"
(cd "$par" && decomposePar > log.decomposePar 2>&1) || e2e_fail "decomposePar failed"
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "rebound: mpirun -np 2 pisoFoam -parallel failed"; }
(cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) || e2e_fail "reconstructPar failed"
pcontacts="$(sed -n 's/.*: \([0-9][0-9]*\) segment contacts with walls in this run (top \([0-9]*\)).*/\2/p' "$par/log.pisoFoam")"
[ "$pcontacts" = "$contacts" ] || e2e_fail "rebound: 2 processors count $pcontacts contacts, serial $contacts"
check "rebound on 2 processors" "$par" 2 --reference "$reb"

# Stick, and a restart that keeps the stuck fibres stuck
st="$box/stick"
make_case "$st" "patchInteraction { top { type stick; } }"
run "$st"
grep -q "patch interaction: top stick bottom rebound" "$st/log.pisoFoam" || e2e_fail "stick: the log does not give the interaction"
nstuck="$(sed -n 's/.*; \([0-9][0-9]*\) fibres stuck to walls$/\1/p' "$st/log.pisoFoam" | tail -n 1)"
[ "${nstuck:-0}" -gt 0 ] || e2e_fail "stick: no fibre stuck"
check stick "$st" 0.5 1 1.5 2 --stuck-held 1 2
rs="$box/stickRestart"
cp -r "$st" "$rs"
rm -rf "$rs"/1.5 "$rs"/2 "$rs"/postProcessing "$rs"/VTK
sed -i "s/^startFrom .*/startFrom       latestTime;/" "$rs/system/controlDict"
run "$rs"
check "stick restarted at 1" "$rs" 2 --stuck-held 1 2 --reference "$st"

# Refused: a name that matches no patch, and a cyclic patch
for bad in "nowhere { type rebound; }" "xMin { type escape; }"; do
    b="$box/bad"
    rm -rf "$b"
    make_case "$b" "patchInteraction { $bad }"
    if (cd "$b" && pisoFoam > log.pisoFoam 2>&1); then
        e2e_fail "patchInteraction { $bad } ran"
    fi
    grep -q "patchInteraction" "$b/log.pisoFoam" && grep -qE "matches no patch|bounds the flow" "$b/log.pisoFoam" \
        || { tail -n 12 "$b/log.pisoFoam"; e2e_fail "patchInteraction { $bad }: the error does not name the entry and why"; }
done
e2e_pass "rebound: $contacts contacts with the top wall, none inside a wall, 2 processors = serial; stick: $nstuck fibres held, also across a restart; bad entries refused"
