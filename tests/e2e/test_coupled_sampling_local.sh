#!/usr/bin/env bash
# End-to-end test: the sampling of U and grad(U) for the segments' tetrahedra
# alone (foam-adapter/src/sampling/LocalCellPointInterpolation) gives the fibres the
# same trajectories as the mesh-wide interpolationCellPoint (forced with the
# debugging switch FIBERFOAM_MESH_WIDE_SAMPLING=1), to 1e-12 of the fibre
# length in every column of every fibre's time series:
#
# 1. shearBox/rigid as it is (pisoFoam, 40 s, 800 steps, through the flip):
#    every step local in the one run, mesh-wide in the other;
# 2. a case where the interpolation weights matter: the box graded in all
#    three directions (unequal cells, face weights other than 1/2), U the
#    shear plus a swirl in a fluid 500 times less viscous (eta = 2e-3 Pa s,
#    so that the swirl decays over about a second: U not linear, grad(U)
#    not uniform), a fibre in the middle, one two cells from the cyclic side
#    z = +5 mm, and one in the second cells from the top wall (local, with
#    the wall's values in the gradient of the cells at the wall, except
#    while it crosses the cyclic sides x = +-5 mm, where its tetrahedra
#    touch them: those steps fall back to the mesh-wide build, alike in
#    both runs); 100 steps of 0.01 s. Run three ways:
#    Gauss linear (computed locally), grad(U) cached by the solver (the
#    registered gradient, its values used locally), and leastSquares (not
#    reproduced locally: every step mesh-wide, checked by the build counts).
# Decomposed runs always build mesh-wide (a processor also interpolates the
# segments other processors send it, not known when it builds): the parallel
# tests (test_parallel*.sh) cover them.
. "$(dirname "$0")/common.sh"
e2e_init coupled_sampling_local
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
unset FIBERFOAM_MESH_WIDE_SAMPLING

# builds LOG: "<mesh-wide> <local>" from the cost line
builds() {
    sed -n 's/.* in \([0-9][0-9]*\) mesh-wide and \([0-9][0-9]*\) local builds.*/\1 \2/p' "$1" | tail -n 1
}

# run DIR [meshWide]: pisoFoam in DIR (prepared), with the debugging switch
run() {
    local dir="$1" mode="${2:-local}"
    if [ "$mode" = meshWide ]; then
        (cd "$dir" && FIBERFOAM_MESH_WIDE_SAMPLING=1 pisoFoam > log.pisoFoam 2>&1) \
            || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "$dir: pisoFoam failed"; }
        grep -q "FIBERFOAM_MESH_WIDE_SAMPLING is set" "$dir/log.pisoFoam" \
            || e2e_fail "$dir: the debugging switch is not reported in the log"
    else
        (cd "$dir" && pisoFoam > log.pisoFoam 2>&1) \
            || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "$dir: pisoFoam failed"; }
    fi
    [ -n "$(builds "$dir/log.pisoFoam")" ] || e2e_fail "$dir: no build counts in the cost line"
}

# same A B: every fibre's series of A and B agree to 1e-12 L; prints the largest difference
same() {
    python3 - "$1" "$2" <<'PY'
import pathlib, sys
length = 1.4e-3
a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
files = sorted(a.glob("postProcessing/fibers/0/fiber*.dat"))
if not files:
    sys.exit(f"no time series in {a}")
worst, rows = 0.0, 0
for fa in files:
    fb = b / fa.relative_to(a)
    ra = [l.split() for l in fa.read_text().splitlines() if l.strip() and not l.startswith("#")]
    rb = [l.split() for l in fb.read_text().splitlines() if l.strip() and not l.startswith("#")]
    if len(ra) != len(rb) or not ra:
        sys.exit(f"{fa.name}: {len(ra)} rows against {len(rb)}")
    for x, y in zip(ra, rb):
        if len(x) != len(y):
            sys.exit(f"{fa.name}: rows of {len(x)} and {len(y)} columns")
        # Time fiberTime e_x e_y e_z lengthError maxBendAngle maxTwistAngle substeps:
        # the end-to-end vector against L, the other columns to the same bound
        for column, (u, v) in enumerate(zip(x, y)):
            d = abs(float(u) - float(v))
            worst = max(worst, d / length if 2 <= column <= 4 else d)
    rows += len(ra)
if worst > 1e-12:
    sys.exit(f"largest difference {worst:.3e} (tolerance 1e-12)")
print(f"{worst:.3e} {rows} {len(files)}")
PY
}

# 1. The tutorial
for mode in local meshWide; do
    dir="$E2E_TMP/shearBox/rigid-$mode"
    e2e_rigid_case "$dir" 40
    e2e_prepare "$dir" "$mode"
    run "$dir" "$mode"
done
read -r mw lo <<< "$(builds "$E2E_TMP/shearBox/rigid-local/log.pisoFoam")"
[ "$mw" = 0 ] && [ "$lo" = 800 ] || e2e_fail "tutorial, local: $mw mesh-wide and $lo local builds (expected 0 and 800)"
read -r mw lo <<< "$(builds "$E2E_TMP/shearBox/rigid-meshWide/log.pisoFoam")"
[ "$mw" = 800 ] && [ "$lo" = 0 ] || e2e_fail "tutorial, mesh-wide: $mw mesh-wide and $lo local builds (expected 800 and 0)"
result="$(same "$E2E_TMP/shearBox/rigid-local" "$E2E_TMP/shearBox/rigid-meshWide" 2>&1)" \
    || e2e_fail "tutorial: local against mesh-wide: $result"
read -r tutorialErr tutorialRows _ <<< "$result"
turn="$(python3 "$E2E_ROOT/tests/e2e/compare_series.py" "$E2E_TMP/shearBox" rigid-local rigid-meshWide | awk '{ print $2 }')"
python3 -c "import sys; sys.exit(0 if $turn > 0.5 else 1)" || e2e_fail "tutorial: the fibre did not flip (|e_y|/L $turn)"

# 2. Graded box, swirling flow, fibres at a wall and at a cyclic side
graded="$E2E_TMP/shearBox/graded"
e2e_rigid_case "$graded" 1
sed -i -e 's/^deltaT .*/deltaT          0.01;/' -e 's/^writeInterval .*/writeInterval   0.5;/' "$graded/system/controlDict"
grep -q "^deltaT          0.01;" "$graded/system/controlDict" || e2e_fail "cannot set deltaT"
sed -i 's/^viscosity .*/viscosity   2e-3;/' "$graded/system/shearBoxParameters"
grep -q "^viscosity   2e-3;" "$graded/system/shearBoxParameters" || e2e_fail "cannot set the viscosity"
sed -i 's/simpleGrading (1 1 1)/simpleGrading (2 0.5 3)/' "$graded/system/blockMeshDict"
grep -q "simpleGrading (2 0.5 3)" "$graded/system/blockMeshDict" || e2e_fail "cannot grade the mesh"
e2e_replace "$graded/system/fiberCloud" "    fibers"$'\n'"    {"$'\n' \
    "    fibers"$'\n'"    {"$'\n'"        side { centre (-0.0011 0.0002 0.0015); direction (1 0.2 0.5); }"$'\n'"        nearWall { centre (-0.0025 0.0042 -0.001); direction (1 0.1 0.2); }"$'\n'
e2e_prepare "$graded" graded
# The shear plus a swirl in x-y and a z component, divergence-free at the
# cell centres' scale only: pisoFoam projects and diffuses it
python3 - "$graded/0/U" "$graded/0/C" <<'PY' || e2e_fail "cannot write the swirling 0/U"
import math, re, sys
upath, cpath = sys.argv[1], sys.argv[2]
def vectors(text):
    i = text.index("internalField")
    m = re.compile(r"nonuniform\s+List<vector>\s*(\d+)\s*\(").search(text, i)
    n = int(m.group(1))
    out, pos = [], m.end()
    for vm in re.finditer(r"\(([^()]*)\)", text[pos:]):
        out.append([float(v) for v in vm.group(1).split()])
        if len(out) == n:
            end = pos + vm.end()
            break
    return out, m.end(), end
utext = open(upath).read()
ctext = open(cpath).read()
u, start, end = vectors(utext)
c, _, _ = vectors(ctext)
h, a = 0.005, 0.01
new = []
for (ux, uy, uz), (x, y, z) in zip(u, c):
    sx, sy = math.sin(math.pi * x / h), math.cos(math.pi * y / (2 * h))
    new.append((ux + a * math.cos(math.pi * x / h) * sy * sy,
                uy + a * sx * math.sin(math.pi * y / h) * 0.5,
                uz + 0.5 * a * math.sin(math.pi * z / h) * sy))
body = "\n" + "\n".join(f"({x:.17g} {y:.17g} {z:.17g})" for x, y, z in new) + "\n"
# the list body: from after "(" to before the closing ")"
close = utext.index(")", end)
open(upath, "w").write(utext[:start] + body + utext[close:])
PY
for variant in gauss cached leastSquares; do
    for mode in local meshWide; do
        [ "$variant" = leastSquares ] && [ "$mode" = meshWide ] && continue
        dir="$E2E_TMP/shearBox/graded-$variant-$mode"
        cp -r "$graded" "$dir"
        case "$variant" in
            cached) foamDictionary -entry cache -set "{ grad(U); }" "$dir/system/fvSolution" > /dev/null ;;
            leastSquares) foamDictionary -entry gradSchemes/default -set "leastSquares" "$dir/system/fvSchemes" > /dev/null ;;
        esac
        run "$dir" "$mode"
    done
done

read -r gmw glo <<< "$(builds "$E2E_TMP/shearBox/graded-gauss-local/log.pisoFoam")"
[ "$gmw" -gt 0 ] && [ "$glo" -gt 0 ] && [ $((gmw + glo)) = 100 ] \
    || e2e_fail "graded, Gauss linear: $gmw mesh-wide and $glo local builds (expected both kinds, 100 in all)"
read -r cmw clo <<< "$(builds "$E2E_TMP/shearBox/graded-cached-local/log.pisoFoam")"
[ "$clo" -gt 0 ] && [ $((cmw + clo)) = 100 ] \
    || e2e_fail "graded, cached grad(U): $cmw mesh-wide and $clo local builds (expected local ones, 100 in all)"
read -r lmw llo <<< "$(builds "$E2E_TMP/shearBox/graded-leastSquares-local/log.pisoFoam")"
[ "$lmw" = 100 ] && [ "$llo" = 0 ] \
    || e2e_fail "graded, leastSquares: $lmw mesh-wide and $llo local builds (expected 100 and 0)"

for variant in gauss cached; do
    result="$(same "$E2E_TMP/shearBox/graded-$variant-local" "$E2E_TMP/shearBox/graded-$variant-meshWide" 2>&1)" \
        || e2e_fail "graded, $variant: local against mesh-wide: $result"
    read -r err rows files <<< "$result"
    [ "$files" = 3 ] || e2e_fail "graded, $variant: $files time series, expected 3 (3 fibres)"
    eval "${variant}Err=$err; ${variant}Rows=$rows"
done
# The swirl must reach the fibres: the graded runs' U differs from the shear
if python3 "$E2E_TMP/shearBox/tools/shearField.py" check "$E2E_TMP/shearBox/graded-gauss-local" --tolerance 1e-3 > /dev/null 2>&1; then
    e2e_fail "graded: the flow is the plain shear (the swirl was not written)"
fi

e2e_pass "local against mesh-wide sampling, largest difference in every column of the series (lengths / L):" \
    "tutorial $tutorialErr over $tutorialRows rows (800 local builds against 800 mesh-wide)," \
    "graded swirl Gauss linear $gaussErr over $gaussRows rows ($glo local and $gmw mesh-wide builds)," \
    "cached grad(U) $cachedErr over $cachedRows rows ($clo local, $cmw mesh-wide); leastSquares all mesh-wide ($lmw);" \
    "tolerance 1e-12"
