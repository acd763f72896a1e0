# Sourced by the two-way tests: closed boxes for pisoFoam written from scratch.
#   tw_case DIR N SIDE GRADING XPATCH   a cube of SIDE m, N^3 cells, blockMesh simpleGrading GRADING
#                                       ("(3 0.4 2)"), walls everywhere or XPATCH cyclic in x; nu 1e-4,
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
if [ "$xp" = cyclic ]; then cat <<EOF2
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
{ hdr volVectorField U; echo "dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0); boundaryField { walls { type noSlip; } $cyc }"; } > $d/0/U
{ hdr volScalarField p; echo "dimensions [0 2 -2 0 0 0 0]; internalField uniform 0; boundaryField { walls { type zeroGradient; } $cyc }"; } > $d/0/p
{ hdr dictionary transportProperties; echo "transportModel Newtonian; nu 1e-4;"; } > $d/constant/transportProperties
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
