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
. "$ROOT/tools/bench-common.sh"
bench_require python3 blockMesh postProcess foamDictionary pisoFoam

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-sampling.XXXXXX")"
[ -n "${BENCH_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
base="$work/base"
bench_shear_case "$base" rigid "$cells"
dt="${deltaT:-$(foamDictionary -entry deltaT -value "$base/system/controlDict")}"
bench_run_control "$base" "$dt" "$steps"

# run NAME LIB FLOW: the case with F generated fibres, print the cost line
run() {
    local name="$1" library="$2" flow="$3"
    local c="$work/$name"
    cp -r "$base" "$c"
    if [ "$flow" = live ]; then
        bench_fiber_cloud "$c" "$library" "$fibres"
    else
        bench_fiber_cloud "$c" "$library" "$fibres" "flow $flow;"
    fi
    (cd "$c" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    PYTHONPATH="$ROOT/tools" python3 - "$c" "$name" "$fibres" "$steps" <<'EOP'
import re, sys, pathlib
from bench_coupled import profile_total
case, name = sys.argv[1], sys.argv[2]
calls, total = profile_total(case, "functionObject::fibers::execute")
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
