# shellcheck shell=bash
# Shared parts of the coupled benchmarks (tools/bench-sampling.sh,
# tools/bench-parcels.sh): the shear-box case at N^3 cells with the exact shear,
# the run control of a timed run, the generated fibre cloud.
#
#   source tools/bench-common.sh
#
#   bench_require CMD...                 stop with a message naming every missing command
#   bench_shear_case DIR TUTORIAL CELLS  tutorials/shearBox/TUTORIAL (0.orig, constant,
#                                        system) in DIR at CELLS^3 cells, meshed, with the
#                                        exact shear in 0/U
#   bench_run_control DIR DT STEPS [START INDEX]
#                                        STEPS steps of DT (from START, default 0, whose
#                                        time index is INDEX), written at the end only,
#                                        OpenFOAM's profiler on
#   bench_fiber_cloud DIR LIB FIBRES [ENTRY...]
#                                        DIR/system/fiberCloud: FIBRES generated fibres
#                                        of 10 segments (seed 1), no VTK, extra ENTRYs
#
# Profiles and the function object's cost line are read by tools/bench_coupled.py.
# Meant to be sourced after tools/foam-env.sh: sets no shell options; a failure
# prints what failed and exits (the benchmarks run with set -e).

BENCH_TOOLS="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
BENCH_ROOT="$(cd "$BENCH_TOOLS/.." && pwd)"

bench_require() {
    local missing=()
    local cmd
    for cmd in "$@"; do
        command -v "$cmd" > /dev/null 2>&1 || missing+=("$cmd")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "missing: ${missing[*]} (OpenFOAM, MPI and python3: ./Alltest or" \
             "tools/install-dependencies.sh installs them)" >&2
        exit 1
    fi
}

bench_shear_case() {
    local dir="$1" tutorial="$2" cells="$3"
    local src="$BENCH_ROOT/tutorials/shearBox"
    [ -d "$src/$tutorial/0.orig" ] || { echo "no tutorial $src/$tutorial" >&2; exit 1; }
    mkdir -p "$dir"
    cp -r "$src/$tutorial/0.orig" "$src/$tutorial/constant" "$src/$tutorial/system" "$dir/"
    rm -f "$dir/system/testMode"
    sed -i "s/(10 10 10)/($cells $cells $cells)/" "$dir/system/blockMeshDict"
    (
        cd "$dir"
        rm -rf 0 && cp -r 0.orig 0
        foamDictionary -expand 0.orig/U > 0/U
        blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; exit 1; }
        postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1 \
            || { tail -n 20 log.cellCentres; exit 1; }
        python3 "$src/tools/shearField.py" write . > log.shearField 2>&1 \
            || { cat log.shearField; exit 1; }
        rm -f 0/Cx 0/Cy 0/Cz
    ) || { echo "building the $tutorial case at ${cells}^3 cells in $dir failed" >&2; exit 1; }
}

bench_run_control() {
    local dir="$1" dt="$2" steps="$3" start="${4:-0}" index="${5:-0}"
    local end
    end="$(python3 -c "print(round($start + $steps*$dt, 10))")"
    # Later entries win: these replace the tutorial's. writeInterval counts the
    # time index from the first run's start: the last step is index + steps.
    cat >> "$dir/system/controlDict" <<EOD
startFrom       latestTime;
deltaT          $dt;
endTime         $end;
writeControl    timeStep;
writeInterval   $((index + steps));
profiling { active true; cpuInfo false; memInfo false; sysInfo false; }
EOD
}

bench_fiber_cloud() {
    local dir="$1" library="$2" fibres="$3"
    shift 3
    local extra=""
    local entry
    for entry in "$@"; do
        extra+="    $entry"$'\n'
    done
    cat > "$dir/system/fiberCloud" <<EOD
fibers
{
    type            fiberCloud;
    libs            ("$library");
    rhoInf          \$density;
    hydrodynamics   segments;
    writeVTK        no;
    maxFiberFiles   0;
$extra    fiberProperties
    {
        segments 10; length 1.4e-3; diameter 7.8e-6; density 1380; youngsModulus 2e9;
    }
    generate { number $fibres; seed 1; }
}
EOD
}
