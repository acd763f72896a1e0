#!/usr/bin/env bash
# End-to-end test: fibres on a two-dimensional mesh (one cell layer in z with
# 'empty' patches, 1 mm thick). The fibres are integrated in three dimensions
# in the flow of the layer: a fibre in the plane of the layer runs; a fibre
# placed across it (a segment outside the layer) is a FatalIOError naming it.
# Documented in foam-adapter/src/fiberCloudFunctionObject.H (Note).
. "$(dirname "$0")/common.sh"
e2e_init two_dimensional
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
base="$E2E_TMP/shearBox/rigid"

# The shear box as one layer: z in [-0.5, 0.5] mm, one cell, empty front and back.
python3 - "$base" <<'PY' || e2e_fail "cannot make the case two-dimensional"
import re, sys
case = sys.argv[1]
p = f"{case}/system/blockMeshDict"
t = open(p).read()
t = t.replace("-5 -5 -5)", "-5 -5 -0.5)").replace("( 5 -5 -5)", "( 5 -5 -0.5)")
t = t.replace("( 5  5 -5)", "( 5  5 -0.5)").replace("(-5  5 -5)", "(-5  5 -0.5)")
t = t.replace("(-5 -5  5)", "(-5 -5  0.5)").replace("( 5 -5  5)", "( 5 -5  0.5)")
t = t.replace("( 5  5  5)", "( 5  5  0.5)").replace("(-5  5  5)", "(-5  5  0.5)")
t = t.replace("(10 10 10)", "(10 10 1)")
t = re.sub(r"zMin\s*\{[^}]*\}", "zMin { type empty; faces ((0 3 2 1)); }", t)
t = re.sub(r"zMax\s*\{[^}]*\}", "zMax { type empty; faces ((4 5 6 7)); }", t)
open(p, "w").write(t)
for f in ("U", "p"):
    p = f"{case}/0.orig/{f}"
    t = open(p).read()
    t = re.sub(r"(z(Min|Max)\s*\{[^}]*type\s+)cyclic;", r"\1empty;", t)
    open(p, "w").write(t)
PY

# name | direction of the fibre | text expected in log.pisoFoam ("" = must run)
checks=(
    "fibre in the plane|(1 1 0)|"
    "fibre across the layer|(0 0 1)|placed outside the mesh"
)
failures=()
for check in "${checks[@]}"; do
    IFS='|' read -r name direction expected <<< "$check"
    dir="$E2E_TMP/shearBox/2d-${direction//[^0-9]/}"
    cp -r "$base" "$dir"
    set +e
    (
        set -euo pipefail
        cd "$dir"
        . ../shearBoxFunctions
        loadFoamEnvironment
        useFiberfoamLibrary
        cleanShearBox
        printf 'endTime 1;\n' > system/testMode
        sed -i "s/direction   (1 0 0);/direction   $direction;/" system/fiberCloud
        # The case's imperfection bends in the x-y plane; a fibre along z bends in x-z.
        if [ "$direction" = "(0 0 1)" ]; then
            sed -i "s/bendPlaneNormal (0 0 1);/bendPlaneNormal (0 1 0);/" system/fiberCloud
        fi
        prepareShearBox
        pisoFoam > log.pisoFoam 2>&1
    ) > "$dir.log" 2>&1
    rc=$?
    set -e
    log="$dir/log.pisoFoam"
    [ -f "$log" ] || { tail -n 20 "$dir.log"; failures+=("$name: pisoFoam did not run"); continue; }
    if [ -z "$expected" ]; then
        if [ "$rc" -ne 0 ] || ! grep -q "placed 1 fibres" "$log" || grep -q "left the mesh" "$log"; then
            echo "$name: did not run through (exit $rc):"; grep -A6 "FATAL\|left the mesh" "$log" | head -n 10
            failures+=("$name: failed")
        else
            echo "$name: ran to t = 1 s in the layer"
        fi
    elif [ "$rc" -eq 0 ]; then
        failures+=("$name: not rejected")
    elif ! grep -qF -- "$expected" "$log" || ! grep -q "two-dimensional mesh" "$log"; then
        echo "$name: exit $rc but the log lacks '$expected':"; grep -A8 "FATAL" "$log" | head -n 12
        failures+=("$name: message lacks '$expected'")
    else
        echo "$name: stopped, exit $rc:"; grep -F -- "$expected" "$log" | head -n 1 | sed 's/^/    /'
    fi
done
# 'generate' with random directions: drawn in the plane of the layer, so that
# every fibre starts inside it (in 3-D directions they would leave the layer)
dir="$E2E_TMP/shearBox/2d-generate"
cp -r "$base" "$dir"
(
    set -euo pipefail
    cd "$dir"
    . ../shearBoxFunctions
    loadFoamEnvironment
    useFiberfoamLibrary
    cleanShearBox
    printf 'endTime 1;\n' > system/testMode
    e2e_replace_fibers system/fiberCloud "generate
    {
        number      50;
        seed        5;
        box         ((-0.003 -0.003 0) (0.003 0.003 0));
        directions  random;
    }"
    prepareShearBox
    pisoFoam > log.pisoFoam 2>&1
) > "$dir.log" 2>&1 || { tail -n 20 "$dir.log" "$dir/log.pisoFoam" 2>/dev/null; failures+=("generate, random directions: the run failed"); }
if [ -f "$dir/log.pisoFoam" ]; then
    if ! grep -q "placed 50 fibres" "$dir/log.pisoFoam"; then
        grep -A6 "FATAL" "$dir/log.pisoFoam" | head -n 8
        failures+=("generate, random directions: the 50 fibres were not placed")
    elif ! grep -q "random directions in the plane of the two-dimensional mesh" "$dir/log.pisoFoam"; then
        failures+=("generate, random directions: the log does not say they are drawn in the plane")
    else
        echo "generate, random directions: 50 fibres placed in the layer"
    fi
fi
[ "${#failures[@]}" -eq 0 ] || e2e_fail "${failures[*]}"
e2e_pass "a fibre in the plane of a one-layer mesh runs; one across the layer is rejected naming it; generate with random directions draws them in the plane (50 fibres placed)"
