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

# tw_couette DIR K [BOX [PROFILE]]  plane Couette flow, shear rate 10/s: walls at y = 0 and BOX L
#                                  (L = 1 mm, BOX 4 unless told) moving at -U and +U, cyclic in x
#                                  and z, a cube of BOX L with cubic cells of L/K, PISO with 4
#                                  correctors; the fluid at rest, or with PROFILE linear already in
#                                  the Couette profile (no start-up transient: in a gap of BOX L its
#                                  slowest mode decays in (BOX L)^2/(pi^2 nu), 0.065 s at 8 L)
tw_couette() {
    local d=$1 k=$2 box=${3:-4} profile=${4:-rest}
    local n=$((box * k)) u internal="uniform (0 0 0)"
    u=$(python3 -c "print(repr(10.0 * $box * 1e-3 / 2))")
    tw_case "$d" 1 1 "(1 1 1)" wall
    cat > "$d/system/blockMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
convertToMeters 1e-3;
vertices ( (0 0 0) ($box 0 0) ($box $box 0) (0 $box 0) (0 0 $box) ($box 0 $box) ($box $box $box) (0 $box $box) );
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
    if [ "$profile" = linear ]; then
        # blockMesh numbers a block's cells x fastest, then y, then z
        internal=$(python3 -c "
n, u = $n, $u
row = '\n'.join(f'({u * (2 * (j + 0.5) / n - 1)!r} 0 0)' for j in range(n) for _ in range(n))
print(f'nonuniform List<vector> {n ** 3} (')
print('\n'.join([row] * n))
print(')')")
    fi
    cat > "$d/0/U" <<EOF
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0]; internalField $internal;
boundaryField { bottom { type fixedValue; value uniform (-$u 0 0); } top { type fixedValue; value uniform ($u 0 0); } "(x|z).*" { type cyclic; } }
EOF
    cat > "$d/0/p" <<EOF
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { "(bottom|top)" { type zeroGradient; } "(x|z).*" { type cyclic; } }
EOF
    sed -i "s/PISO { nCorrectors 2;/PISO { nCorrectors 4;/" "$d/system/fvSolution"
}

# tw_couette_run DIR COUPLING END DT FIBRES  the tw_couette case in DIR run by pisoFoam to END in
#                                  steps of DT with the fibres dictionary FIBRES (neutrally buoyant
#                                  fibres, no gravity), fields written at the end only; COUPLING
#                                  oneWay, corrected (twoWay, the default drag) or uncorrected
#                                  (selfInteraction uncorrected), two-way with the semi-implicit source
tw_couette_run() {
    local d=$1 coupling=$2 end=$3 dt=$4 fibres=$5 extra steps
    case "$coupling" in
        oneWay) extra="coupling oneWay;" ;;
        corrected) extra="coupling twoWay;" ;;
        uncorrected) extra="coupling twoWay; selfInteraction uncorrected;" ;;
        *) echo "tw_couette_run: unknown coupling $coupling" >&2; return 2 ;;
    esac
    steps=$(python3 -c "print(round($end / $dt))")
    tw_control "$d" "$end" "$dt" "$steps" "$fibres" "$extra gravity no;"
    [ "$coupling" = oneWay ] || tw_fvoptions "$d" "semiImplicit yes;"
    (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$d/log.pisoFoam" >&2; echo "$d: pisoFoam failed" >&2; return 1; }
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
