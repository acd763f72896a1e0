#!/usr/bin/env bash
# The fibre coupling's cost against OpenFOAM's own parcel step, in the shear box
# of tutorials/shearBox/rigid at N^3 cells: the fiberCloud function object in
# pisoFoam and simpleFoam (generated fibres of 10 segments), serial and
# decomposed, against icoUncoupledKinematicParcelFoam in the same mesh and flow
# with as many parcels as segments (cellPoint interpolation of U, sphereDrag,
# manualInjection at random positions, no gravity). A figure-printing
# benchmark, not a test.
#
#   tools/bench-parcels.sh [--quick] [--cells N] [--fibres "F..."] [--steps S]
#                          [--reps R] [--ranks "1 2"] [--solvers "pisoFoam simpleFoam"]
#                          [--deltaT DT] [--keep]
#
#   --quick       a smoke run: 20^3 cells, 100 fibres, 2 steps, 1 repetition
#   --cells N     N^3 cells (default 50: 125 000 cells)
#   --fibres F    fibre counts (default "1000 10000"); parcels: 10 per fibre
#   --steps S     timed steps per run (default 4)
#   --reps R      repetitions (default 3)
#   --ranks L     rank counts (default "1 2"; decomposePar method simple, split in x)
#   --solvers L   fibre solvers (default "pisoFoam simpleFoam")
#   --deltaT DT   time step, s (default the tutorial's 0.05 s; simpleFoam: the
#                 fibre time per iteration)
#   --keep        keep the cases (the folder is printed)
#
# All runs are interleaved (for each repetition: for each rank count and fibre
# count: pisoFoam, simpleFoam, parcels), so that the machine's load falls on all
# alike. Per run, the fibre figures are the function object's own split (its
# "cost per segment-step" line at the end of the log: sampling after the first
# step, the exchange over processors, the output, the core step), the parcel
# figure is the profiler's cloud::solve (profiling { active true; }) per
# parcel-step; the parcels are injected in a step of their own before the timed
# run, which restarts from it. A field the cost line does not print is n/a.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() {
    sed -n '/^#   tools\/bench-parcels.sh/,/^#   --keep/p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
}
cells=50
fibres="1000 10000"
steps=4
reps=3
ranks="1 2"
solvers="pisoFoam simpleFoam"
deltaT=""
keep=""
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) cells=20; fibres=100; steps=2; reps=1; shift ;;
        --cells) cells="$2"; shift 2 ;;
        --fibres) fibres="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --reps) reps="$2"; shift 2 ;;
        --ranks) ranks="$2"; shift 2 ;;
        --solvers) solvers="$2"; shift 2 ;;
        --deltaT) deltaT="$2"; shift 2 ;;
        --keep) keep=1; shift ;;
        *) usage ;;
    esac
done
for r in $ranks; do
    case "$r" in 1|2) ;; *) echo "--ranks: $r (allowed: 1 2)" >&2; exit 2 ;; esac
done
for s in $solvers; do
    case "$s" in pisoFoam|simpleFoam) ;; *) echo "--solvers: $s (allowed: pisoFoam simpleFoam)" >&2; exit 2 ;; esac
done

lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
[ -f "$lib" ] || { echo "no $lib: run tools/build-adapter.sh" >&2; exit 1; }
. "$ROOT/tools/foam-env.sh"
. "$ROOT/tools/bench-common.sh"
read -ra solverList <<< "$solvers"
need=(python3 blockMesh postProcess foamDictionary icoUncoupledKinematicParcelFoam "${solverList[@]}")
case " $ranks " in *" 2 "*) need+=(decomposePar mpirun) ;; esac
bench_require "${need[@]}"
report="$ROOT/tools/bench_coupled.py"

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-parcels.XXXXXX")"
if [ -n "$keep" ]; then echo "cases in $work"; else trap 'rm -rf "$work"' EXIT; fi
results="$work/results.jsonl"
: > "$results"

# A case DIR decomposed in place into 2 subdomains split in x
decompose() {
    (cd "$1" && decomposePar -force "${@:2}" > log.decomposePar 2>&1) \
        || { tail -n 20 "$1/log.decomposePar"; exit 1; }
}

# solve DIR SOLVER RANKS: run it, the log in DIR/log.SOLVER
solve() {
    local dir="$1" solver="$2" np="$3"
    if [ "$np" = 1 ]; then
        (cd "$dir" && "$solver" > "log.$solver" 2>&1)
    else
        (cd "$dir" && mpirun --allow-run-as-root --oversubscribe -np "$np" "$solver" -parallel \
            > "log.$solver" 2>&1)
    fi || { tail -n 30 "$dir/log.$solver"; echo "$solver failed in $dir" >&2; exit 1; }
}

# Seconds since START (date +%s.%N)
elapsed() {
    python3 -c "import sys, time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$1"
}

dt="${deltaT:-$(foamDictionary -entry deltaT -value "$ROOT/tutorials/shearBox/rigid/system/controlDict")}"

# The bases: mesh and exact shear, one per solver, decomposed copies
echo "building the shear box at ${cells}^3 cells"
for solver in $solvers; do
    tutorial=rigid
    [ "$solver" = simpleFoam ] && tutorial=rigidSimpleFoam
    bench_shear_case "$work/base-$solver-1" "$tutorial" "$cells"
    if [ "$solver" = simpleFoam ]; then
        bench_run_control "$work/base-$solver-1" 1 "$steps"
    else
        bench_run_control "$work/base-$solver-1" "$dt" "$steps"
    fi
    case " $ranks " in *" 2 "*)
        cp -r "$work/base-$solver-1" "$work/base-$solver-2"
        decompose "$work/base-$solver-2" ;;
    esac
done

# Parcel cases: injected in one step, the timed runs restart from it
parcelBase="$work/base-parcels"
bench_shear_case "$parcelBase" rigid "$cells"
rm -f "$parcelBase/system/fiberCloud"
sed -i '/^functions/,$d' "$parcelBase/system/controlDict"
cat >> "$parcelBase/system/controlDict" <<EOD
application     icoUncoupledKinematicParcelFoam;
EOD
bench_run_control "$parcelBase" "$dt" 1
cat >> "$parcelBase/constant/transportProperties" <<'EOD'
rhoInf          [1 -3 0 0 0 0 0] $density;
EOD
cat > "$parcelBase/constant/g" <<'EOD'
FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }
dimensions      [0 1 -2 0 0 0 0];
value           (0 0 0);
EOD
# The fibres' material as spheres of their diameter; one parcel a particle
cat > "$parcelBase/constant/kinematicCloudProperties" <<'EOD'
FoamFile { version 2.0; format ascii; class dictionary; object kinematicCloudProperties; }
solution
{
    active          true;
    coupled         false;
    transient       yes;
    cellValueSourceCorrection off;
    // The fewest tracking stops the solver allows: the cheapest parcel step
    maxCo           1;
    sourceTerms { schemes {} }
    interpolationSchemes { rho cell; U cellPoint; mu cell; }
    integrationSchemes { U Euler; }
}
constantProperties
{
    rho0            1380;
    youngsModulus   2e9;
    poissonsRatio   0.35;
}
subModels
{
    particleForces { sphereDrag; }
    injectionModels
    {
        positions
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0;
            positionsFile   "kinematicCloudPositions";
            U0              (0 0 0);
            sizeDistribution { type fixedValue; fixedValueDistribution { value 7.8e-6; } }
        }
    }
    dispersionModel none;
    // The shear moves the parcels along the walls and across the cyclic patches
    patchInteractionModel standardWallInteraction;
    standardWallInteractionCoeffs { type rebound; }
    heatTransferModel none;
    surfaceFilmModel none;
    stochasticCollisionModel none;
    collisionModel  none;
}
cloudFunctions {}
EOD

# prepare the injected parcel case for N parcels and R ranks
for n in $fibres; do
    p=$((10 * n))
    for np in $ranks; do
        c="$work/parcels-$p-$np-injected"
        cp -r "$parcelBase" "$c"
        # Inside the 10 mm box, clear of the walls by 0.1 mm
        python3 "$report" positions "$c/constant/kinematicCloudPositions" "$p" 1 0.0049
        solve "$c" icoUncoupledKinematicParcelFoam 1
        injected="$(grep -o 'Current number of parcels *= *[0-9]*' "$c/log.icoUncoupledKinematicParcelFoam" \
            | tail -n 1 | grep -o '[0-9]*$')"
        [ "$injected" = "$p" ] || { echo "injected ${injected:-no} of $p parcels in $c" >&2; exit 1; }
        bench_run_control "$c" "$dt" "$steps" "$dt" 1
        rm -rf "$c"/*/uniform/profiling
        [ "$np" = 1 ] || decompose "$c" -latestTime
    done
done

echo "shear box ${cells}^3 cells; fibres: $fibres (10 segments each); $steps steps of $dt s" \
     "(simpleFoam: iterations, fibre time $dt s each); ranks: $ranks; $reps repetitions"
echo "load at the start: $(uptime)"
for rep in $(seq 1 "$reps"); do
    for np in $ranks; do
        for n in $fibres; do
            for solver in $solvers; do
                c="$work/run-$solver-$n-$np-$rep"
                cp -r "$work/base-$solver-$np" "$c"
                extra=()
                [ "$solver" = simpleFoam ] && extra=("fiberDeltaT $dt;")
                bench_fiber_cloud "$c" "$lib" "$n" "${extra[@]}"
                start="$(date +%s.%N)"
                solve "$c" "$solver" "$np"
                wall="$(elapsed "$start")"
                python3 "$report" fibre-run "$c" "$c/log.$solver" "$solver" "$np" "$n" "$rep" \
                    "$wall" >> "$results"
                echo "  rep $rep: $solver, $n fibres, $np rank(s): $wall s"
                [ -n "$keep" ] || rm -rf "$c"
            done
            p=$((10 * n))
            c="$work/run-parcels-$p-$np-$rep"
            cp -r "$work/parcels-$p-$np-injected" "$c"
            start="$(date +%s.%N)"
            solve "$c" icoUncoupledKinematicParcelFoam "$np"
            wall="$(elapsed "$start")"
            python3 "$report" parcel-run "$c" "$c/log.icoUncoupledKinematicParcelFoam" "$np" "$p" \
                "$rep" "$wall" >> "$results"
            echo "  rep $rep: icoUncoupledKinematicParcelFoam, $p parcels, $np rank(s): $wall s"
            [ -n "$keep" ] || rm -rf "$c"
        done
    done
done
echo "load at the end: $(uptime)"
echo
python3 "$report" summary "$results"
