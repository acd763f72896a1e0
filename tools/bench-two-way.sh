#!/usr/bin/env bash
# Cost of two-way coupling against one-way in the shear box: the same generated fibres in the
# same flow, once with coupling oneWay and once with coupling twoWay and the fvOption
# fiberForceSource (semi-implicit). Prints per run the function object's cost per segment-step
# (OpenFOAM's profiler), its split from the cost line of the log (sampling; with two-way, the
# deposit: the segments to their cells, their reactions, the spreading), and the whole solver
# run's ExecutionTime (CPU); then the two-way run's time over the one-way run's. A figure-printing
# benchmark, not a test.
#
#   tools/bench-two-way.sh [--cells N] [--fibres F] [--steps S] [--deltaT DT]
#
#   --cells N     N^3 cells (default 50: 125 000 cells)
#   --fibres F    generated fibres of 10 segments (default 10000)
#   --steps S     pisoFoam time steps per run (default 4)
#   --deltaT DT   time step, s (default 0.01)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cells=50
fibres=10000
steps=4
deltaT=0.01
while [ $# -gt 0 ]; do
    case "$1" in
        --cells) cells="$2"; shift 2 ;;
        --fibres) fibres="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --deltaT) deltaT="$2"; shift 2 ;;
        *) echo "usage: $0 [--cells N] [--fibres F] [--steps S] [--deltaT DT]" >&2; exit 2 ;;
    esac
done
lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
[ -f "$lib" ] || { echo "no $lib: run tools/build-adapter.sh" >&2; exit 1; }
. "$ROOT/tools/foam-env.sh"
. "$ROOT/tools/bench-common.sh"
bench_require python3 blockMesh postProcess foamDictionary pisoFoam

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-two-way.XXXXXX")"
[ -n "${BENCH_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
base="$work/base"
bench_shear_case "$base" rigid "$cells"
bench_run_control "$base" "$deltaT" "$steps"

# run NAME COUPLING: the case with F generated fibres; prints the figures, writes NAME.clock
run() {
    local name="$1" coupling="$2"
    local c="$work/$name"
    cp -r "$base" "$c"
    bench_fiber_cloud "$c" "$lib" "$fibres" "hydrodynamics slenderBody;" "coupling $coupling;"
    if [ "$coupling" = twoWay ]; then
        cat > "$c/constant/fvOptions" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
fibres { type fiberForceSource; libs ("$lib"); fields (U); semiImplicit yes; }
EOD
    fi
    (cd "$c" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    PYTHONPATH="$ROOT/tools" python3 - "$c" "$name" "$work/$name.clock" <<'EOP'
import re, sys, pathlib
from bench_coupled import profile_total
case, name, clock_file = sys.argv[1:]
calls, total = profile_total(case, "functionObject::fibers::execute")
log = pathlib.Path(case, "log.pisoFoam").read_text()
placed = int(re.search(r"placed \d+ fibres \((\d+) segments\)", log).group(1))
after = [int(x) for x in re.findall(r"fiberCloud fibers: \d+ fibres, (\d+) segments", log)]
sampled = ([placed] + after)[:calls]
clock = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+)", log)[-1])
pathlib.Path(clock_file).write_text(repr(clock))
sampling = re.search(r"sampling ([0-9.eE+-]+) us", log)
deposit = re.search(r"two-way deposit \([^)]*\) ([0-9.eE+-]+) us", log)
print(f"{name:8s} execute() {1e6 * total / sum(sampled):8.3f} us per segment-step over {calls}"
      f" profiled steps ({placed} segments); sampling {float(sampling.group(1)):.3f} us"
      + (f", deposit {float(deposit.group(1)):.3f} us" if deposit else "")
      + f" per segment-step; pisoFoam ExecutionTime {clock:g} s")
EOP
}

echo "shear box ${cells}^3 cells, $fibres fibres, $steps pisoFoam steps of $deltaT s"
run oneWay oneWay
run twoWay twoWay
python3 -c "print(f'two-way run / one-way run (ExecutionTime, the solver included): {$(cat "$work/twoWay.clock")/$(cat "$work/oneWay.clock"):.3f}')"
