#!/usr/bin/env bash
# Cost of the fiberCloud function object per segment-step in a shear box: the
# time OpenFOAM's profiler measures in the function object's execute() (sampling
# U and grad(U) at every segment centre and the core's step), divided by the
# segment-steps, and the function object's own split (sampling: location,
# interpolation, building grad(U) and the point interpolations; core step).
# A figure-printing benchmark, not a test.
#
#   tools/bench-sampling.sh [--cells N] [--fibres F] [--steps S] [--deltaT DT] [--before LIB]
#
#   --cells N     N^3 cells (default 50: 125 000 cells)
#   --fibres F    fibres of 10 segments at random positions (default 2000)
#   --steps S     pisoFoam time steps per run (default 4)
#   --deltaT DT   time step, s (default the tutorial's 0.05 s: at 50^3 cells a
#                 segment near a wall crosses up to 6 cells per step; 0.01 s: about 1)
#   --before LIB  also run an other libfiberFoam.so (e.g. built from main) and
#                 print its cost beside this build's
#
# Runs (each after the same mesh and exact shear): this build with flow live,
# this build with flow frozen, and LIB (flow live) when given. Prints one line
# per run: us per segment-step in execute(), and this build's split.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cells=50
fibres=2000
steps=4
before=""
deltaT=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cells) cells="$2"; shift 2 ;;
        --fibres) fibres="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --deltaT) deltaT="$2"; shift 2 ;;
        --before) before="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"; shift 2 ;;
        *) echo "usage: $0 [--cells N] [--fibres F] [--steps S] [--deltaT DT] [--before LIB]" >&2; exit 2 ;;
    esac
done
lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
[ -f "$lib" ] || { echo "no $lib: run tools/build-adapter.sh" >&2; exit 1; }
[ -z "$before" ] || [ -f "$before" ] || { echo "no $before" >&2; exit 1; }
. "$ROOT/tools/foam-env.sh"

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-sampling.XXXXXX")"
[ -n "${BENCH_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
src="$ROOT/tutorials/shearBox"
base="$work/base"
mkdir -p "$base"
cp -r "$src/rigid/0.orig" "$src/rigid/constant" "$src/rigid/system" "$base/"
sed -i "s/(10 10 10)/($cells $cells $cells)/" "$base/system/blockMeshDict"
dt="${deltaT:-$(foamDictionary -entry deltaT -value "$base/system/controlDict")}"
end="$(python3 -c "print($steps*$dt)")"
cat >> "$base/system/controlDict" <<EOD
deltaT          $dt;
endTime         $end;
writeControl    timeStep;
writeInterval   $steps;
profiling { active true; cpuInfo false; memInfo false; sysInfo false; }
EOD
(
    cd "$base"
    rm -rf 0 && cp -r 0.orig 0
    foamDictionary -expand 0.orig/U > 0/U
    blockMesh > log.blockMesh 2>&1
    postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1
    python3 "$src/tools/shearField.py" write . > log.shearField 2>&1
    rm -f 0/Cx 0/Cy 0/Cz
)

# run NAME LIB FLOW: the case with F generated fibres, print the cost line
run() {
    local name="$1" library="$2" flow="$3"
    local c="$work/$name"
    cp -r "$base" "$c"
    local flowEntry=""
    [ "$flow" = live ] || flowEntry="flow $flow;"
    cat > "$c/system/fiberCloud" <<EOD
fibers
{
    type            fiberCloud;
    libs            ("$library");
    rhoInf          \$density;
    hydrodynamics   segments;
    writeVTK        no;
    maxFiberFiles   0;
    $flowEntry
    fiberProperties
    {
        segments 10; length 1.4e-3; diameter 7.8e-6; density 1380; youngsModulus 2e9;
    }
    generate { number $fibres; seed 1; }
}
EOD
    (cd "$c" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    python3 - "$c" "$name" "$fibres" "$steps" <<'EOP'
import re, sys, pathlib
case, name = sys.argv[1], sys.argv[2]
prof = sorted(pathlib.Path(case).glob("*/uniform/profiling"))[-1].read_text()
total, calls = 0.0, 0
for m in re.finditer(r'description\s+"functionObject::fibers::execute";\s*calls\s+(\d+);\s*totalTime\s+([0-9.eE+-]+);', prof):
    calls += int(m.group(1))
    total += float(m.group(2))
log = pathlib.Path(case, "log.pisoFoam").read_text()
placed = int(re.search(r"placed \d+ fibres \((\d+) segments\)", log).group(1))
# Segments sampled in step k: placed, then those left after step k-1
after = [int(x) for x in re.findall(r"fiberCloud fibers: \d+ fibres, (\d+) segments", log)]
sampled = ([placed] + after)[:calls]
split = re.search(r"first sampling.*", log)
print(f"{name:8s} execute() {1e6 * total / sum(sampled):7.3f} us per segment-step"
      f" over the {calls} profiled steps ({placed} segments placed)")
if split:
    print("         " + split.group(0))
EOP
}

echo "shear box ${cells}^3 cells, $fibres fibres, $steps pisoFoam steps of $dt s"
run live "$lib" live
run frozen "$lib" frozen
[ -z "$before" ] || run before "$before" live
