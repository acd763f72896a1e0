#!/usr/bin/env bash
# End-to-end test: the warnings that save a run, each in a case made to trigger
# it, each given once, and none of them in the tutorials:
# - fibres moving more than a cell per step: rigidSimpleFoam with the fibre at
#   y = 3 mm (u = 0.014 m/s) and fiberDeltaT 0.2 s: about 2.8 cells a step;
# - a fibre bent below its resolution: 4 segments of 0.35 mm on an arc of
#   radius 0.3 mm (1.17 rad between neighbours, past 1 rad);
# - flow frozen from a field that is not converged: the rigid case started
#   from U = 0 inside the moving walls;
# - fibres leaving the mesh: 20 fibres at 45 degrees, 0.55 mm from the top
#   wall, turning upright in the shear, the top wall letting them escape; one
#   warning, then a count per write time that adds up to the lines of
#   escaped.dat.
. "$(dirname "$0")/common.sh"
e2e_init warnings
e2e_need pisoFoam simpleFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
courant="cells per fibre time step"
bend="bent more sharply than its"
frozen="flow frozen, but the solver's first step starts from a flow that is not converged"
left="left the mesh (segment"

run() { # DIR: the case's solver, log.<solver>
    local app
    app="$(foamDictionary -entry application -value "$1/system/controlDict")"
    (cd "$1" && "$app" > "log.$app" 2>&1) || { tail -n 20 "$1/log.$app"; e2e_fail "$(basename "$1"): $app failed"; }
    (cd "$1" && checkFiberCloudRan "log.$app") || e2e_fail "$(basename "$1"): the fibres did not run"
    echo "$1/log.$app"
}
count() { grep -cF -- "$1" "$2" || true; }
fired_once() { # NAME TEXT LOG
    local n
    n="$(count "$2" "$3")"
    [ "$n" = 1 ] || e2e_fail "$1: '$2' appears $n times in $(basename "$3") (expected once)"
}
quiet() { # NAME LOG
    local w
    for w in "$courant" "$bend" "$frozen" "$left"; do
        [ "$(count "$w" "$2")" = 0 ] || e2e_fail "$1: warns '$w': $(grep -m1 -F -- "$w" "$2")"
    done
}

# Fibre Courant number
c="$box/courant"
cp -r "$box/rigidSimpleFoam" "$c"
printf 'endTime 20;\n' > "$c/system/testMode"
sed -i "s/^writeInterval .*/writeInterval   10;/" "$c/system/controlDict"
e2e_replace "$c/system/fiberCloud" "fiberDeltaT     0.05;" "fiberDeltaT     0.2;" \
    "centre      (0 0 0);" "centre      (0 0.003 0);"
e2e_prepare "$c" courant
log="$(run "$c")"
fired_once courant "$courant" "$log"
co="$(sed -n 's/.*fibre Courant number (flow speed at a fibre centre x fibre time step \/ cell size) up to \([0-9.e+-]*\) .*/\1/p' "$log" | head -n 1)"
python3 -c "import sys; sys.exit(0 if 2.5 < float('${co:-0}') < 3.1 else 1)" \
    || e2e_fail "courant: the log's fibre Courant number is '${co:-none}', expected about 2.8 (0.014 m/s x 0.2 s / 1 mm)"

# A fibre bent below its resolution
b="$box/bend"
e2e_rigid_case "$b" 1
sed -i "s/^writeInterval .*/writeInterval   1;/" "$b/system/controlDict"
e2e_replace "$b/system/fiberCloud" "segments        10;" "segments        4;" \
    "curvatureRadius 0.14; " "curvatureRadius 3e-4; "
e2e_prepare "$b" bend
log="$(run "$b")"
fired_once bend "$bend" "$log"
quiet_bend="$(count "$courant" "$log")"

# flow frozen from a field that is not converged
f="$box/frozen"
e2e_rigid_case "$f" 0.5
sed -i "s/^writeInterval .*/writeInterval   0.5;/" "$f/system/controlDict"
e2e_add_entry "$f/system/fiberCloud" "flow            frozen;"
e2e_prepare "$f" frozen
python3 - "$f/0/U" <<'PY'
import re, sys
p = sys.argv[1]
t = open(p).read()
t = re.sub(r"internalField\s+nonuniform[^;]*;", "internalField   uniform (0 0 0);", t, flags=re.S)
open(p, "w").write(t)
PY
log="$(run "$f")"
fired_once frozen "$frozen" "$log"

# Fibres leaving the mesh: one warning, then counts per write time
r="$box/removal"
e2e_rigid_case "$r" 2
sed -i "s/^writeInterval .*/writeInterval   0.5;/" "$r/system/controlDict"
e2e_add_entry "$r/system/fiberCloud" "patchInteraction { top { type escape; } }"
e2e_replace_fibers "$r/system/fiberCloud" "generate
{
    number      20;
    seed        4;
    box         ((-0.004 0.00445 -0.004) (0.004 0.00445 0.004));
    direction   (-1 1 0);
}"
e2e_prepare "$r" removal
log="$(run "$r")"
fired_once removal "$left" "$log"
summed="$(sed -n 's/.*: \([0-9][0-9]*\) fibres left the mesh since the last write time.*/\1/p' "$log" | paste -sd+ | bc)"
listed="$(grep -vc '^#' "$r"/postProcessing/fibers/0/escaped.dat || true)"
[ "${summed:-0}" -gt 1 ] && [ "${summed:-0}" = "$listed" ] \
    || e2e_fail "removal: the write-time counts add up to ${summed:-0}, escaped.dat lists $listed (need more than 1, equal)"
grep -q "$listed fibres left the mesh in this run: top $listed (escaped.dat)" "$log" \
    || e2e_fail "removal: the end of the log does not count the $listed removals through the top wall: $(grep -m1 'left the mesh in this run' "$log")"
patches="$(grep -v '^#' "$r"/postProcessing/fibers/0/escaped.dat | awk '{print $4}' | sort -u | paste -sd,)"
[ "$patches" = top ] || e2e_fail "removal: escaped.dat names the patches '$patches', expected top (the wall the fibres turn into)"

# Quiet in the tutorials (rigid to 2 s, periodic to 1 s)
t1="$box/quiet_rigid"
e2e_rigid_case "$t1" 2
sed -i "s/^writeInterval .*/writeInterval   1;/" "$t1/system/controlDict"
e2e_prepare "$t1" quiet_rigid
quiet "rigid tutorial" "$(run "$t1")"
t2="$box/quiet_periodic"
cp -r "$box/periodic" "$t2"
printf 'endTime 1;\nwriteInterval 1;\n' > "$t2/system/testMode"
e2e_prepare "$t2" quiet_periodic
quiet "periodic tutorial" "$(run "$t2")"

e2e_pass "each warning once where triggered (fibre Courant number $co; bend; frozen unconverged; removals $summed counted at the write times = escaped.dat), none in the rigid and periodic tutorials"
