# The channel of the injection tests: sourced by them, not run.
#
#   e2e_channel_case DIR END_TIME INJECTION [FIBERS]
#       a channel 20 x 10 x 4 mm (x, y, z) at DIR: 20 x 10 x 4 cells, graded in y
#       (the last cell 4 times the first: the inlet's faces differ in area), an
#       inlet at x = 0 (fixedValue U = (0.05 0 0)), an outlet at x = 20 mm and slip
#       walls, so that the flow is the uniform 0.05 m/s that icoFoam keeps; a cell
#       zone 'middle' (12 < x < 16 mm, by topoSet). icoFoam, deltaT 5 ms, to
#       END_TIME, written every 0.1 s (binary, so that a restart continues exactly),
#       flow frozen. The fibre function object 'fibers' (5 segments, 2 mm, 0.1 mm)
#       with INJECTION (the 'injection' dictionary's injectors) and FIBERS (a
#       'fibers' dictionary's fibres, default none).
#       decomposeParDict: 2 processors, simple (1 2 1): the inlet split in y.

e2e_channel_case() {
    local dir="$1" end="$2" injection="$3" fibers="${4:-}"
    mkdir -p "$dir/system" "$dir/constant" "$dir/0"
    local head='FoamFile { version 2.0; format ascii; class dictionary; object'
    cat > "$dir/system/blockMeshDict" <<EOD
$head blockMeshDict; }
convertToMeters 0.001;
vertices ( (0 0 0) (20 0 0) (20 10 0) (0 10 0) (0 0 4) (20 0 4) (20 10 4) (0 10 4) );
blocks ( hex (0 1 2 3 4 5 6 7) (20 10 4) simpleGrading (1 4 1) );
boundary
(
    inlet  { type patch; faces ((0 4 7 3)); }
    outlet { type patch; faces ((1 2 6 5)); }
    walls  { type wall;  faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
EOD
    cat > "$dir/system/topoSetDict" <<EOD
$head topoSetDict; }
actions
(
    { name middle; type cellSet; action new; source boxToCell; box (0.012 -1 -1) (0.016 1 1); }
    { name middle; type cellZoneSet; action new; source setToCellZone; set middle; }
);
EOD
    cat > "$dir/system/controlDict" <<EOD
$head controlDict; }
application     icoFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         $end;
deltaT          0.005;
writeControl    runTime;
writeInterval   0.1;
purgeWrite      0;
writeFormat     binary;
writePrecision  15;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
functions { #include "fiberCloud" }
EOD
    cat > "$dir/system/fiberCloud" <<EOD
fibers
{
    type            fiberCloud;
    libs            (fiberFoam);
    rhoInf          1000;
    flow            frozen;
    fiberProperties { segments 5; length 2e-3; diameter 1e-4; youngsModulus 1e8; }
    $fibers
    injection
    {
$injection
    }
}
EOD
    cat > "$dir/system/fvSchemes" <<EOD
$head fvSchemes; }
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOD
    cat > "$dir/system/fvSolution" <<EOD
$head fvSolution; }
solvers
{
    p { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    pFinal { \$p; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
EOD
    cat > "$dir/system/decomposeParDict" <<EOD
$head decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (1 2 1); delta 0.001; }
EOD
    cat > "$dir/constant/transportProperties" <<EOD
$head transportProperties; }
nu              1e-6;
EOD
    cat > "$dir/0/U" <<EOD
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0.05 0 0);
boundaryField
{
    inlet  { type fixedValue; value uniform (0.05 0 0); }
    outlet { type zeroGradient; }
    walls  { type slip; }
}
EOD
    cat > "$dir/0/p" <<EOD
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    inlet  { type zeroGradient; }
    outlet { type fixedValue; value uniform 0; }
    walls  { type zeroGradient; }
}
EOD
    (cd "$dir" && blockMesh > log.blockMesh 2>&1 && topoSet > log.topoSet 2>&1) \
        || e2e_fail "$(basename "$dir"): blockMesh or topoSet failed (logs in $dir)"
}

# e2e_run DIR [NPROCS]: icoFoam in DIR (log.icoFoam, appended to), on NPROCS
# processors (decomposed first when there is no processor0), or fail
e2e_run() {
    local dir="$1" np="${2:-1}"
    if [ "$np" -gt 1 ]; then
        [ -d "$dir/processor0" ] || (cd "$dir" && decomposePar > log.decomposePar 2>&1) \
            || e2e_fail "$(basename "$dir"): decomposePar failed"
        (cd "$dir" && mpirun --allow-run-as-root --oversubscribe -np "$np" icoFoam -parallel >> log.icoFoam 2>&1) \
            || { tail -n 30 "$dir/log.icoFoam"; e2e_fail "$(basename "$dir"): icoFoam on $np processors failed"; }
    else
        (cd "$dir" && icoFoam >> log.icoFoam 2>&1) \
            || { tail -n 30 "$dir/log.icoFoam"; e2e_fail "$(basename "$dir"): icoFoam failed"; }
    fi
    grep -q "^fiberCloud fibers" "$dir/log.icoFoam" || e2e_fail "$(basename "$dir"): the fibre function object did not run"
}
