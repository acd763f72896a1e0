#!/usr/bin/env bash
# End-to-end test: decomposed runs equal the serial run for decompositions whose
# processor boundaries are not planes, meet at edges and corners, and split the
# cyclic pairs. The case is shearBox/periodic (10^3 cells, cyclic in x and z)
# with 40 of its fibres (generate, seed 7), a time series row every step, for
# 20 steps (t = 1 s; the sampling errors these runs guard against showed from the
# first step).
# - pisoFoam, frozen flow: simple (3 1 1) (333 cells a processor: staircase
#   boundaries), simple (1 4 1) (staircases on 4 ranks), hierarchical (2 1 2)
#   (both processor boundaries planes, the zMin/zMax pair split between
#   processors, 4 subdomains meeting at an edge) and manual (random blocks of
#   2 x 3 x 2 cells on 3 ranks: subdomains neither convex nor connected,
#   meeting at edges and corners, across both cyclic pairs);
# - pisoFoam, live flow: simple (3 1 1) and the manual decomposition;
# - simpleFoam (fiberDeltaT 0.05 s): live flow with the manual decomposition,
#   frozen with simple (1 4 1);
# - a restart onto another number of ranks: 2 ranks (simple (2 1 1)) to
#   t = 0.5, reconstructPar, then the manual decomposition on 3 ranks to t = 1.
# Every row of every fibre (end-to-end vector) equals the serial run's to 1e-10
# of the fibre length. And the comparison sees a wrong sample: with
# FIBERFOAM_OPENFOAM_POINT_VALUES=1 (v1912's volPointInterpolation values at the
# coupled points, wrong where a cyclic patch meets a processor boundary) the
# manual decomposition must differ from serial by more than 1e-6 L.
. "$(dirname "$0")/common.sh"
e2e_init parallel_decompositions
e2e_need pisoFoam simpleFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

box="$E2E_TMP/shearBox"
compare="$E2E_ROOT/tests/e2e/compare_fibres.py"

# The base cases: the periodic tutorial with 40 fibres, a row every step, no VTK,
# binary time folders (a restart starts from the exact state)
make_case() { # DIR FLOW(frozen|live) SOLVER(pisoFoam|simpleFoam)
    local dir="$1"
    cp -r "$box/periodic" "$dir"
    e2e_replace "$dir/system/fiberCloud" "number          200;" "number          40;"
    e2e_add_entry "$dir/system/fiberCloud" "flow            $2;"
    e2e_add_entry "$dir/system/fiberCloud" "seriesInterval  1;"
    e2e_add_entry "$dir/system/fiberCloud" "writeVTK        no;"
    if [ "$3" = simpleFoam ]; then
        cp "$box/rigidSimpleFoam/system/fvSchemes" "$box/rigidSimpleFoam/system/fvSolution" "$dir/system/"
        e2e_add_entry "$dir/system/fiberCloud" "fiberDeltaT     0.05;"
        foamDictionary -entry application -set simpleFoam "$dir/system/controlDict" > /dev/null
        foamDictionary -entry deltaT -set 1 "$dir/system/controlDict" > /dev/null
        foamDictionary -entry writeControl -set timeStep "$dir/system/controlDict" > /dev/null
        printf 'endTime 20;\nwriteInterval 10;\n' > "$dir/system/testMode"
    else
        printf 'endTime 1;\nwriteInterval 0.5;\n' > "$dir/system/testMode"
    fi
    e2e_prepare "$dir" "$(basename "$dir")"
    foamDictionary -entry writeFormat -set binary "$dir/system/controlDict" > /dev/null
}

decompose() { # DIR NPROCS METHOD COEFFS
    if [ "$3" = manual ]; then
        # Random blocks of 2 x 3 x 2 cells on 3 processors (seed 11)
        e2e_manual_decomposition "$1" "$2" 11 2 3 2
    else
        cat > "$1/system/decomposeParDict" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $2;
method          $3;
coeffs          { $4 }
EOD
    fi
    (cd "$1" && rm -rf processor* && decomposePar > log.decomposePar 2>&1) \
        || { tail -n 20 "$1/log.decomposePar"; e2e_fail "$(basename "$1"): decomposePar ($3) failed"; }
}

run_solver() { # DIR [NPROCS]
    local app
    app="$(foamDictionary -entry application -value "$1/system/controlDict")"
    if [ -n "${2:-}" ]; then
        (cd "$1" && mpirun --allow-run-as-root --oversubscribe -np "$2" "$app" -parallel > "log.$app" 2>&1) \
            || { tail -n 20 "$1/log.$app"; e2e_fail "$(basename "$1"): mpirun -np $2 $app -parallel failed"; }
    else
        (cd "$1" && "$app" > "log.$app" 2>&1) \
            || { tail -n 20 "$1/log.$app"; e2e_fail "$(basename "$1"): $app failed"; }
    fi
    (cd "$1" && checkFiberCloudRan "log.$app") || e2e_fail "$(basename "$1"): the function object did not run"
}

summary=()
worst=0
# against REF: every row to 1e-10 L (40 fibres x 20 rows, or fewer after --after)
check_against() { # REF RUN LABEL [compare options]
    local result err off rows fibres
    result="$(python3 "$compare" "$1" "$2" "${@:4}" 2>&1)" || e2e_fail "$3: $result"
    read -r err off rows fibres <<< "$result"
    python3 -c "import sys; sys.exit(0 if $err <= 1e-10 else 1)" \
        || e2e_fail "$3 vs serial: max |e - e_serial| / L = $err, $off of $fibres fibres off by more than 1e-10 L (over $rows rows)"
    summary+=("$3 $err")
    worst="$(python3 -c "print(max($worst, $err))")"
}

variant() { # NAME FLOW SOLVER NPROCS METHOD COEFFS ; against serial_FLOW_SOLVER
    local dir="$box/$1"
    make_case "$dir" "$2" "$3"
    decompose "$dir" "$4" "$5" "$6"
    run_solver "$dir" "$4"
    check_against "$box/serial_$2_$3" "$dir" "$1" --min-rows 800
}

for flow_solver in "frozen pisoFoam" "live pisoFoam" "frozen simpleFoam" "live simpleFoam"; do
    read -r flow solver <<< "$flow_solver"
    make_case "$box/serial_${flow}_$solver" "$flow" "$solver"
    run_solver "$box/serial_${flow}_$solver"
done

variant simple311 frozen pisoFoam 3 simple "n (3 1 1);"
variant simple141 frozen pisoFoam 4 simple "n (1 4 1);"
variant hierarchical212 frozen pisoFoam 4 hierarchical "n (2 1 2); order xyz;"
variant manual3 frozen pisoFoam 3 manual "dataFile \"cellDecomposition\";"
variant live_simple311 live pisoFoam 3 simple "n (3 1 1);"
variant live_manual3 live pisoFoam 3 manual "dataFile \"cellDecomposition\";"
variant simpleFoam_live_manual3 live simpleFoam 3 manual "dataFile \"cellDecomposition\";"
variant simpleFoam_simple141 frozen simpleFoam 4 simple "n (1 4 1);"

# The comparison sees a wrong sample: the manual decomposition with v1912's
# point values at the coupled points
wrong="$box/wrong_manual3"
make_case "$wrong" frozen pisoFoam
decompose "$wrong" 3 manual "dataFile \"cellDecomposition\";"
FIBERFOAM_OPENFOAM_POINT_VALUES=1 run_solver "$wrong" 3
result="$(python3 "$compare" "$box/serial_frozen_pisoFoam" "$wrong" 2>&1)" || e2e_fail "wrong sample: $result"
read -r wrongErr wrongOff _ _ <<< "$result"
python3 -c "import sys; sys.exit(0 if $wrongErr > 1e-6 else 1)" \
    || e2e_fail "with volPointInterpolation's values at the coupled points the manual decomposition differs from serial by only $wrongErr L: the comparison would not see a wrong sample"

# Restart onto another number of ranks: 2 ranks to t = 0.5, reconstructed,
# 3 irregular subdomains from there to t = 1
first="$box/restart_2ranks"
make_case "$first" frozen pisoFoam
printf 'endTime 0.5;\nwriteInterval 0.5;\n' > "$first/system/testMode"
decompose "$first" 2 simple "n (2 1 1);"
run_solver "$first" 2
(cd "$first" && reconstructPar -time 0.5 > log.reconstructPar 2>&1) \
    || { tail -n 20 "$first/log.reconstructPar"; e2e_fail "reconstructPar -time 0.5 failed"; }
second="$box/restart_3ranks"
mkdir -p "$second"
cp -r "$first/constant" "$first/system" "$first/0.5" "$second/"
printf 'endTime 1;\nwriteInterval 0.5;\n' > "$second/system/testMode"
foamDictionary -entry startTime -set 0.5 "$second/system/controlDict" > /dev/null
decompose "$second" 3 manual "dataFile \"cellDecomposition\";"
run_solver "$second" 3
grep -q "restored 40 of 40 fibres" "$second/log.pisoFoam" \
    || e2e_fail "restart on 3 ranks: the 40 fibres were not restored from the reconstructed cloud at t = 0.5 ($(grep -m1 'restored' "$second/log.pisoFoam" || echo 'no restore line'))"
check_against "$box/serial_frozen_pisoFoam" "$first" "restart_first_leg_2ranks" --min-rows 400
check_against "$box/serial_frozen_pisoFoam" "$second" "restart_continued_3ranks" --after 0.5 --min-rows 400

e2e_pass "40 fibres, every row against serial (tolerance 1e-10 L), max |e - e_serial| / L: ${summary[*]}; largest $worst; with v1912's point values the manual decomposition is off by $wrongErr L ($wrongOff fibres)"
