# Sourced by the two-way tests: closed boxes for pisoFoam written from scratch.
#   tw_case DIR N SIDE GRADING XPATCH   a cube of SIDE m, N^3 cells, blockMesh simpleGrading GRADING
#                                       ("(3 0.4 2)"), walls everywhere, XPATCH cyclic in x, or
#                                       XPATCH periodic: cyclic in x, y and z; nu 1e-4 (NU to change it),
#                                       laminar, fluid at rest, decomposeParDict simple (2 1 1)
#   tw_control DIR END DT WRITE FIBRES EXTRA   controlDict with a fiberCloud: 10-segment fibres, L 1 mm,
#                                       d 20 um, density 8000, gravity -y, rhoInf 1000; FIBRES its fibres
#                                       dictionary, EXTRA more entries (coupling twoWay;)
#   tw_fvoptions DIR [ENTRIES]          constant/fvOptions with a fiberForceSource
#   tw_checks LOG                       the FIBERFOAM_CHECK_SPREADING lines: "adjointness total" each
tw_case() {
local d=$1 n=$2 b=$3 g=$4 xp=$5
mkdir -p $d/system $d/constant $d/0
hdr() { printf 'FoamFile { version 2.0; format ascii; class %s; object %s; }\n' $1 $2; }
{ hdr dictionary blockMeshDict
cat <<EOF2
convertToMeters $b;
vertices ( (0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1) );
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n $n) simpleGrading $g );
boundary
(
EOF2
if [ "$xp" = periodic ]; then cat <<EOF2
  xMin { type cyclic; neighbourPatch xMax; faces ((0 4 7 3)); }
  xMax { type cyclic; neighbourPatch xMin; faces ((1 2 6 5)); }
  yMin { type cyclic; neighbourPatch yMax; faces ((0 1 5 4)); }
  yMax { type cyclic; neighbourPatch yMin; faces ((3 7 6 2)); }
  zMin { type cyclic; neighbourPatch zMax; faces ((0 3 2 1)); }
  zMax { type cyclic; neighbourPatch zMin; faces ((4 5 6 7)); }
EOF2
elif [ "$xp" = cyclic ]; then cat <<EOF2
  xMin { type cyclic; neighbourPatch xMax; faces ((0 4 7 3)); }
  xMax { type cyclic; neighbourPatch xMin; faces ((1 2 6 5)); }
  walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
EOF2
else cat <<EOF2
  walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
EOF2
fi
echo ");"; } > $d/system/blockMeshDict
cyc=""; [ "$xp" = cyclic ] && cyc='"x.*" { type cyclic; }'
[ "$xp" = periodic ] && cyc='"(x|y|z).*" { type cyclic; }'
{ hdr volVectorField U; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0); boundaryField { \"walls.*\" { type noSlip; } $cyc }"; } > $d/0/U
{ hdr volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0; boundaryField { \"walls.*\" { type zeroGradient; } $cyc }"; } > $d/0/p
{ hdr dictionary transportProperties; echo "transportModel Newtonian; nu ${NU:-1e-4};"; } > $d/constant/transportProperties
{ hdr dictionary turbulenceProperties; echo "simulationType laminar;"; } > $d/constant/turbulenceProperties
{ hdr dictionary fvSchemes; cat <<EOF2
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOF2
} > $d/system/fvSchemes
{ hdr dictionary fvSolution; cat <<EOF2
solvers
{
    p { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    pFinal { \$p; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-14; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
EOF2
} > $d/system/fvSolution
{ hdr dictionary decomposeParDict; echo "numberOfSubdomains 2; method simple; coeffs { n (2 1 1); }"; } > $d/system/decomposeParDict
}

tw_control() {
local d=$1
cat > $d/system/controlDict <<EOF2
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application pisoFoam; startFrom startTime; startTime 0; stopAt endTime; endTime $2; deltaT $3;
writeControl timeStep; writeInterval $4; writeFormat ascii; writePrecision 17; timePrecision 8; runTimeModifiable false;
functions
{
    fibers
    {
        type fiberCloud; libs ("libfiberFoam.so"); rhoInf 1000; writeVTK no;
        gravity yes; g (0 -9.81 0);
        seriesInterval 1;
        $6
        fiberProperties { segments 10; length 1e-3; diameter 2e-5; density 8000; youngsModulus 2e9; }
        $5
    }
}
EOF2
}
tw_fvoptions() {
cat > $1/constant/fvOptions <<EOF2
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
fibres { type fiberForceSource; libs ("libfiberFoam.so"); fields (U); ${2:-} }
EOF2
}
tw_checks() {
    grep "spreading check" "$1" \
        | sed 's/.*relative difference \([0-9eE.+-]*\);.*relative difference \([0-9eE.+-]*\)$/\1 \2/'
}

# tw_settling_case DIR K BOX   a closed cube of BOX fibre lengths (L = 1 mm) with cubic cells of L/K in
#                              its middle 2 L and cells growing by at most 15 % from there to the
#                              walls (blockMesh multi-grading), otherwise as tw_case walls
tw_settling_case() {
local d=$1 k=$2 box=$3
tw_case "$d" 1 "$(python3 -c "print($box * 1e-3)")" "(1 1 1)" wall
local grading
grading=$(python3 - "$k" "$box" <<'PY'
import math, sys
k, box = int(sys.argv[1]), float(sys.argv[2])
dx, outer = 1.0 / k, (box - 2.0) / 2            # in fibre lengths
# m cells growing geometrically by q from dx next to the middle: dx (q^m - 1)/(q - 1) = outer
def span(q, m):
    return dx * (m if q - 1 < 1e-12 else (q**m - 1) / (q - 1))
m = 1
while span(1.15, m) < outer:
    m += 1
lo, hi = 1.0, 1.15
for _ in range(100):
    q = 0.5 * (lo + hi)
    lo, hi = (q, hi) if span(q, m) < outer else (lo, q)
q = hi
r = q ** (m - 1)
n = 2 * m + 2 * k
f = lambda x: repr(x)
sec = f"(({f(outer / box)} {f(m / n)} {f(1 / r)}) ({f(2 / box)} {f(2 * k / n)} 1) ({f(outer / box)} {f(m / n)} {f(r)}))"
print(n, sec)
PY
)
local n=${grading%% *} sec=${grading#* }
sed -i "s/hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading (1 1 1)/hex (0 1 2 3 4 5 6 7) ($n $n $n) simpleGrading ($sec $sec $sec)/" "$d/system/blockMeshDict"
}

# tw_sweep_start ROOT NAME [DIR]  for the two-way sweeps in tools/: OpenFOAM's environment, the
#                                  build's library first on the library path, the work folder DIR
#                                  (or a temporary one, removed at exit) made the current folder,
#                                  NU 1e-3
tw_sweep_start() {
    local root=$1 name=$2 dir=${3:-}
    # shellcheck source=/dev/null
    . "$root/tools/foam-env.sh"
    export LD_LIBRARY_PATH="${FIBERFOAM_BUILD_DIR:-$root/build}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    if [ -z "$dir" ]; then
        dir=$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-$name.XXXXXX")
        # shellcheck disable=SC2064
        trap "rm -rf '$dir'" EXIT
    fi
    mkdir -p "$dir"
    cd "$dir"
    export NU=1e-3
}
