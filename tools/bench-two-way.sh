#!/usr/bin/env bash
# Cost of two-way coupling against one-way in the shear box: the same generated fibres in the
# same flow, once with coupling oneWay and twice with coupling twoWay and the fvOption
# fiberForceSource (semi-implicit, then explicit). Prints per run the function object's cost per
# segment-step (OpenFOAM's profiler), its split from the cost line of the log (sampling; with
# two-way, the deposit: locating the segments where the step left them, which the next sampling
# then finds in place, and the reactions with the spreading), the U and p iterations a step, and
# the solver's ExecutionTime (CPU) a step after the first; then each two-way run's time a step over
# the one-way run's. A figure-printing benchmark, not a test.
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

# A flow both runs solve alike. The exact shear is degenerate: its y and z components are zero
# to round-off, so their residuals are round-off over a round-off norm and the one-way run's U
# solver spends its 1000 iterations on them every step (two-way, the fibres' force makes them
# solvable). So the shear gets a smooth perturbation of 1 % of the wall speed in every component,
# zero on the walls (y = +-h). The solvers take production tolerances (p 1e-6 with relTol 0.05,
# pFinal relTol 0, U 1e-5) instead of the tutorial's round-off ones, and U a multigrid solver: at
# this viscosity (nu dt/dx^2 of about 2.5e4) a Gauss-Seidel smoother alone needs up to 1000 sweeps,
# and two-way its semi-implicit drag on the diagonal would cut that tenfold, which would be the
# conditioning's gain, not the coupling's cost.
(
    cd "$base"
    foamDictionary -entry solvers/p/tolerance -set 1e-6 system/fvSolution > /dev/null
    foamDictionary -entry solvers/p/relTol -set 0.05 system/fvSolution > /dev/null
    foamDictionary -entry solvers/pFinal -set '{ solver PCG; preconditioner DIC; tolerance 1e-6; relTol 0; }' system/fvSolution > /dev/null
    foamDictionary -entry solvers/U -set '{ solver GAMG; smoother GaussSeidel; tolerance 1e-5; relTol 0; }' system/fvSolution > /dev/null
    PYTHONPATH="$ROOT/tutorials/shearBox/tools" python3 - <<'EOP'
import math, re
from shearField import cell_centres, read_parameter
rate, h = read_parameter(".", "shearRate"), read_parameter(".", "halfHeight")
centres = cell_centres(".")
lo = [min(c[i] for c in centres) for i in range(3)]
hi = [max(c[i] for c in centres) for i in range(3)]
text = open("0/U").read()
start = text.index("(", text.index("internalField")) + 1
end = text.index(";", start)
body = text[start:end]
values = re.findall(r"\(([^()]*)\)", body)
assert len(values) == len(centres), (len(values), len(centres))
out = []
for (x, y, z), v in zip(centres, values):
    u = [float(a) for a in v.split()]
    sx = math.sin(2 * math.pi * (x - lo[0]) / (hi[0] - lo[0]))
    sz = math.cos(2 * math.pi * (z - lo[2]) / (hi[2] - lo[2]))
    wall = math.cos(0.5 * math.pi * y / h)          # zero on the walls y = +-h
    a = 0.01 * rate * h * wall
    out.append(f"({u[0] + a * sz} {u[1] + a * sx} {u[2] + a * sx * sz})")
open("0/U", "w").write(text[:start] + "\n" + "\n".join(out) + "\n)\n" + text[end:])
EOP
) || { echo "perturbing the shear in $base failed" >&2; exit 1; }

# run NAME COUPLING [SEMI]: the case with F generated fibres (two-way with the fvOption's
# semiImplicit SEMI); prints the figures, writes NAME.clock (ExecutionTime per step after the first)
run() {
    local name="$1" coupling="$2" semi="${3:-yes}"
    local c="$work/$name"
    cp -r "$base" "$c"
    bench_fiber_cloud "$c" "$lib" "$fibres" "hydrodynamics slenderBody;" "coupling $coupling;"
    if [ "$coupling" = twoWay ]; then
        cat > "$c/constant/fvOptions" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
fibres { type fiberForceSource; libs ("$lib"); fields (U); semiImplicit $semi; }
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
clocks = [float(x) for x in re.findall(r"ExecutionTime = ([0-9.eE+-]+)", log)]
# The first step also places the fibres and builds the mesh search: left out
per_step = (clocks[-1] - clocks[0]) / max(len(clocks) - 1, 1)
pathlib.Path(clock_file).write_text(repr(per_step))
steps = len(clocks)
u_iterations = sum(int(x) for x in re.findall(r"Solving for U[xyz],.*No Iterations (\d+)", log))
p_iterations = sum(int(x) for x in re.findall(r"Solving for p,.*No Iterations (\d+)", log))
sampling = re.search(r"sampling ([0-9.eE+-]+) us", log)
deposit = re.search(r"two-way deposit ([0-9.eE+-]+) us per segment-step \(the segments located"
                    r"[^;]* their states ([0-9.eE+-]+); their reactions and the spreading"
                    r" ([0-9.eE+-]+)\)", log)
print(f"{name:14s} execute() {1e6 * total / sum(sampled):.3f} us per segment-step over {calls}"
      f" profiled steps ({placed} segments); sampling {float(sampling.group(1)):.3f} us"
      + (f", deposit {float(deposit.group(1)):.3f} us (locating the moved segments"
         f" {float(deposit.group(2)):.3f}, the spreading {float(deposit.group(3)):.3f})"
         if deposit else "")
      + f" per segment-step; U iterations {u_iterations / steps:.1f} and p iterations"
      f" {p_iterations / steps:.1f} a step; pisoFoam ExecutionTime {clocks[-1]:g} s,"
      f" {per_step:.3f} s a step after the first")
EOP
}

echo "shear box ${cells}^3 cells, $fibres fibres, $steps pisoFoam steps of $deltaT s"
run oneWay oneWay
run twoWay twoWay yes
run twoWayExplicit twoWay no
python3 - "$work" <<'EOP'
import sys, pathlib
w = pathlib.Path(sys.argv[1])
one = float((w / "oneWay.clock").read_text())
for name, what in (("twoWay", "semi-implicit"), ("twoWayExplicit", "explicit")):
    print(f"two-way ({what}) over one-way, ExecutionTime a step after the first (the solver"
          f" included): {float((w / (name + '.clock')).read_text()) / one:.3f}")
EOP
