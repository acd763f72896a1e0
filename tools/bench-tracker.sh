#!/usr/bin/env bash
# The frozen-flow tracker against the fibres' own cost in the function object, on the
# pitzDaily tutorial (issue target: the tracker's whole run at most 2 x that cost).
#
#   tools/bench-tracker.sh [WORKDIR]
#
# 1. tutorials/pitzDaily's flow and fibres (./Allrun -test) in WORKDIR (default: a new
#    temporary folder): the tracker's run, its wall time (ExecutionTime at the end of
#    log.uncoupledFiberFoam);
# 2. the same fibres as a function object under simpleFoam, continuing the converged flow
#    with flow frozen and fiberDeltaT = the tracker's deltaT, for the tracker's number of
#    steps: the fibres' own cost from the function object's cost line (sampling, core step,
#    output and bookkeeping per segment-step, times the segment-steps) and the run's
#    whole wall time;
# prints both and the ratio tracker / fibres' own cost. A command of its own: a few
# minutes, not part of ./Alltest.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-tracker.XXXXXX")}"
mkdir -p "$work"
. "$ROOT/tools/foam-env.sh"
export LD_LIBRARY_PATH="$ROOT/build${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export PATH="$ROOT/build:$PATH"

rm -rf "$work/pitzDaily" "$work/shearBox"
cp -r "$ROOT/tutorials/pitzDaily" "$work/pitzDaily"
cp -r "$ROOT/tutorials/shearBox" "$work/shearBox"
export FIBERFOAM_ROOT="$ROOT"
(cd "$work/pitzDaily" && ./Allclean && ./Allrun -test > log.Allrun 2>&1) \
    || { tail -n 20 "$work/pitzDaily/log.Allrun"; echo "bench-tracker: the tutorial failed" >&2; exit 1; }

pd="$work/pitzDaily"
steps="$(python3 -c "print(round(0.06 / 2e-5))")"
fo="$pd/functionObject"
rm -rf "$fo"
cp -r "$pd/flow" "$fo"
latest="$(cd "$fo" && foamListTimes -latestTime -noZero | tail -n 1)"
(cd "$fo" && rm -rf $(foamListTimes -noZero | grep -vx "$latest") log.*)
end=$((latest + steps))
python3 - "$fo" "$latest" "$end" "$pd/system/fiberCloud" <<'PY'
import re, sys
case, start, end, fiber_cloud = sys.argv[1:]
cd = open(f"{case}/system/controlDict").read()
cd = re.sub(r"^startFrom .*", "startFrom       latestTime;", cd, flags=re.M)
cd = re.sub(r"^endTime .*", f"endTime         {end};", cd, flags=re.M)
cd = re.sub(r"^writeInterval .*", f"writeInterval   {int(end) - int(start)};", cd, flags=re.M)
cd = cd.replace("functions\n{", "functions\n{\n    #include \"fiberCloud\"", 1)
open(f"{case}/system/controlDict", "w").write(cd)
fc = open(fiber_cloud).read()
fc = fc.replace("    rhoInf          1000;", "    rhoInf          1000;\n    flow            frozen;\n    fiberDeltaT     2e-5;", 1)
open(f"{case}/system/fiberCloud", "w").write(fc)
sol = open(f"{case}/system/fvSolution").read()
sol = re.sub(r"residualControl\s*\{[^}]*\}", "", sol)
open(f"{case}/system/fvSolution", "w").write(sol)
PY
(cd "$fo" && simpleFoam > log.simpleFoam 2>&1) || { tail -n 20 "$fo/log.simpleFoam"; exit 1; }

python3 - "$pd/fibres/log.uncoupledFiberFoam" "$fo/log.simpleFoam" <<'PY'
import re, sys
def wall(log):
    t = re.findall(r"ExecutionTime = ([0-9.e+-]+) s\s+ClockTime = ([0-9.e+-]+) s", open(log).read())
    return float(t[-1][0])
def fibres(log):
    text = open(log).read()
    m = re.search(r"cost per segment-step over (\d+) segment-steps.*?sampling ([0-9.e+-]+) us.*?"
                  r"core step ([0-9.e+-]+) us per segment-step; output \(time series and cloud\) "
                  r"([0-9.e+-]+) us.*?bookkeeping \([^)]*\) ([0-9.e+-]+) us", text, re.S)
    if not m:
        sys.exit(f"{log}: no cost line")
    n = int(m.group(1))
    return n * sum(float(m.group(k)) for k in (2, 3, 4, 5)) * 1e-6, n
tracker = wall(sys.argv[1])
own, n = fibres(sys.argv[2])
whole = wall(sys.argv[2])
print(f"segment-steps {n}")
print(f"function object under simpleFoam (flow frozen): whole run {whole:.2f} s CPU, the fibres' own cost {own:.2f} s")
print(f"tracker uncoupledFiberFoam: whole run {tracker:.2f} s CPU")
print(f"ratio tracker / fibres' own cost: {tracker / own:.2f} (target <= 2)")
PY
