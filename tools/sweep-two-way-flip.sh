#!/usr/bin/env bash
# A rigid fibre's flip in shear, two-way, at several meshes: the time it takes to turn from -45
# to -135 degrees from the flow direction, against Jeffery's orbit of the model's equivalent
# aspect ratio (Cox's r_e, which the one-way fibre follows), one-way, corrected and uncorrected.
# Prints a table. A sweep of its own, not a test.
#
#   tools/sweep-two-way-flip.sh [--cells-per-length "4 8"] [--work DIR]
#
# The flow: plane Couette flow, walls at y = 0 and 4 L moving at -U and +U (shear rate 10/s),
# cyclic in x and z, a cube of 4 L with cubic cells of L/K; nu 1e-4, rho 1000 (Re = gamma L^2/nu
# = 0.1). The fibre: L 1 mm, d 50 um (r 20, r_e 14.33), 10 segments, rigid, neutrally buoyant,
# at the middle, in the shear plane at -20 degrees. pisoFoam with 4 correctors at nu dt/dx^2 = 16
# (dt = 0.16 s / K^2), the semi-implicit source, to t = 0.55 s. The fluid starts at rest; the
# gap's slowest mode decays in (4 L)^2/(pi^2 nu) = 0.016 s, so the flow is the developed Couette
# flow long before the fibre reaches -45 degrees (about 0.25 s); the flip to -135 takes 0.2 s.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ks="4 8"
work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cells-per-length) ks=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1 (--cells-per-length, --work)" >&2; exit 2 ;;
    esac
done
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
tw_sweep_start "$ROOT" flip "$work"
export NU=1e-4

# couette DIR K: the case, its flow developed from rest
couette() {
    local d=$1 k=$2 n=$((4 * $2))
    tw_case "$d" 1 1 "(1 1 1)" wall
    cat > "$d/system/blockMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
convertToMeters 1e-3;
vertices ( (0 0 0) (4 0 0) (4 4 0) (0 4 0) (0 0 4) (4 0 4) (4 4 4) (0 4 4) );
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n $n) simpleGrading (1 1 1) );
boundary
(
    bottom { type wall; faces ((0 1 5 4)); }
    top { type wall; faces ((3 7 6 2)); }
    xMin { type cyclic; neighbourPatch xMax; faces ((0 4 7 3)); }
    xMax { type cyclic; neighbourPatch xMin; faces ((1 2 6 5)); }
    zMin { type cyclic; neighbourPatch zMax; faces ((0 3 2 1)); }
    zMax { type cyclic; neighbourPatch zMin; faces ((4 5 6 7)); }
);
EOF
    cat > "$d/0/U" <<EOF
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField { bottom { type fixedValue; value uniform (-0.02 0 0); } top { type fixedValue; value uniform (0.02 0 0); } "(x|z).*" { type cyclic; } }
EOF
    cat > "$d/0/p" <<EOF
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { "(bottom|top)" { type zeroGradient; } "(x|z).*" { type cyclic; } }
EOF
    sed -i "s/PISO { nCorrectors 2;/PISO { nCorrectors 4;/" "$d/system/fvSolution"
}

run() {
    local d=$1 k=$2 coupling=$3 extra dt steps
    case "$coupling" in
        oneWay) extra="coupling oneWay;" ;;
        corrected) extra="coupling twoWay;" ;;
        uncorrected) extra="coupling twoWay; selfInteraction uncorrected;" ;;
    esac
    couette "$d" "$k"
    dt=$(python3 -c "print(repr(0.16 / $k ** 2))")
    steps=$(python3 -c "print(round(0.55 / (0.16 / $k ** 2)))")
    tw_control "$d" 0.55 "$dt" "$steps" \
        "fibers { flip { centre (0.002 0.002 0.002); direction (0.9396926207859084 -0.3420201433256687 0); segments 10; diameter 5e-5; density 1000; youngsModulus 1e12; } }" \
        "$extra gravity no;"
    [ "$coupling" = oneWay ] || tw_fvoptions "$d" "semiImplicit yes;"
    (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$d/log.pisoFoam" >&2; echo "$d: pisoFoam failed" >&2; exit 1; }
}

for k in $ks; do
    for c in oneWay corrected uncorrected; do
        run "${c}_k$k" "$k" "$c"
    done
done
python3 - $ks <<'PY'
import math, sys
r = 20.0
r_e = 1.24 * r / math.sqrt(math.log(r))
gamma = 10.0
# Jeffery in the shear plane: d theta/dt = -gamma (r_e^2 sin^2 + cos^2) / (r_e^2 + 1), theta from x
def jeffery(a, b, n=200000):
    h = (b - a) / n
    s = sum(1 / ((r_e**2 * math.sin(a + (i + 0.5) * h) ** 2 + math.cos(a + (i + 0.5) * h) ** 2)
                 / (r_e**2 + 1) * gamma) for i in range(n))
    return abs(s * h)
theory = jeffery(math.radians(-45), math.radians(-135))
def flip(d):
    t, th = [], []
    for line in open(d + "/postProcessing/fibers/0/fiber0.dat"):
        if line.startswith("#"):
            continue
        row = line.split()
        a = math.degrees(math.atan2(float(row[3]), float(row[2])))
        a = a - 180 if a > 0 else a          # the fibre's axis: (-180, 0]
        t.append(float(row[0])); th.append(a)
    def cross(level):
        for i in range(1, len(t)):
            if th[i - 1] > level >= th[i]:
                return t[i - 1] + (level - th[i - 1]) / (th[i] - th[i - 1]) * (t[i] - t[i - 1])
        return float("nan")
    return cross(-135) - cross(-45)
print(f"Jeffery (r_e {r_e:.2f}), -45 to -135 degrees: {theory:.5f} s")
for k in sys.argv[1:]:
    cells = ", ".join(f"{c} {flip(f'{c}_k{k}'):.5f} s ({flip(f'{c}_k{k}') / theory:.4f})"
                      for c in ("oneWay", "corrected", "uncorrected"))
    print(f"L/dx {k}: {cells}")
PY
