#!/usr/bin/env bash
# The time the fibre adds to pisoFoam's run in tutorials/shearBox/rigid, with
# implicit and with explicit bending: the tutorial run without the function
# object, with it (bending implicit, the default) and with it and
# `bending explicit;`, interleaved (none, implicit, explicit, none, ...) so that
# the load of the shared machine falls on all three alike. A figure-printing
# benchmark, not a test.
#
#   tools/bench-fibre-cost.sh [--runs R] [--end T] [--lib LIB]
#
#   --runs R    runs of each kind (default 3)
#   --end T     endTime, s (default 40: 800 steps of the tutorial's 0.05 s); a
#               multiple of the tutorial's writeInterval (10 s), so that the last
#               step writes the profile
#   --lib LIB   the libfiberFoam.so to measure (default build/libfiberFoam.so)
#
# Every run has OpenFOAM's profiler on (`profiling { active true; }`). Printed per
# run: the whole run's CPU time (pisoFoam's last ExecutionTime), the profiler's
# time in the function object's execute(), and the function object's own split
# (its "cost per segment-step" line). Then the medians of each kind, the added
# CPU time (with the function object minus without) and the ratios
# explicit / implicit of the added CPU time and of execute().
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs=3
end=40
lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --end) end="$2"; shift 2 ;;
        --lib) lib="$2"; shift 2 ;;
        *) echo "usage: $0 [--runs R] [--end T] [--lib LIB]" >&2; exit 2 ;;
    esac
done
[ -f "$lib" ] || { echo "no $lib: run tools/build-adapter.sh" >&2; exit 1; }
lib="$(cd "$(dirname "$lib")" && pwd)/$(basename "$lib")"
. "$ROOT/tools/foam-env.sh"

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-fibre-cost.XXXXXX")"
[ -n "${BENCH_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
src="$ROOT/tutorials/shearBox"
base="$work/base"
mkdir -p "$base"
cp -r "$src/rigid/0.orig" "$src/rigid/constant" "$src/rigid/system" "$base/"
rm -f "$base/system/testMode"
interval="$(foamDictionary -entry writeInterval -value "$base/system/controlDict")"
python3 -c "import sys; e, w = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if e > 0 and abs(e / w - round(e / w)) < 1e-9 else 1)" "$end" "$interval" \
    || { echo "--end $end: must be a positive multiple of the writeInterval $interval s" >&2; exit 2; }
printf 'endTime %s;\n' "$end" > "$base/system/testMode"
cat >> "$base/system/controlDict" <<EOD
profiling { active true; cpuInfo false; memInfo false; sysInfo false; }
EOD
# The tutorial's function object, loaded from LIB
sed -i "s|libs *(\"libfiberFoam.so\");|libs (\"$lib\");|" "$base/system/fiberCloud"
grep -q "\"$lib\"" "$base/system/fiberCloud" || { echo "cannot set libs in system/fiberCloud" >&2; exit 1; }
(
    cd "$base"
    rm -rf 0 && cp -r 0.orig 0
    foamDictionary -expand 0.orig/U > 0/U
    blockMesh > log.blockMesh 2>&1
    postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1
    python3 "$src/tools/shearField.py" write . > log.shearField 2>&1
    rm -f 0/Cx 0/Cy 0/Cz
)

# run KIND INDEX: one pisoFoam run; appends "KIND cpu execute steps calls" to results
results="$work/results"
: > "$results"
run() {
    local kind="$1" i="$2"
    local c="$work/$kind.$i"
    cp -r "$base" "$c"
    case "$kind" in
        none) : > "$c/system/fiberCloud" ;;
        implicit) ;;
        explicit) sed -i 's/^\( *\)rhoInf /\1bending         explicit;\n&/' "$c/system/fiberCloud"
                  grep -q "bending *explicit;" "$c/system/fiberCloud" ;;
    esac
    (cd "$c" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    python3 - "$c" "$kind" "$i" "$results" <<'EOP'
import re, sys, pathlib
case, kind, i, results = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
log = (case / "log.pisoFoam").read_text()
cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log)[-1])
steps = len(re.findall(r"^Time = ", log, re.M))
profiles = sorted(case.glob("*/uniform/profiling"), key=lambda p: float(p.parent.parent.name))
execute, calls = 0.0, 0
if kind != "none":
    prof = profiles[-1].read_text()
    for m in re.finditer(r'description\s+"functionObject::fibers::execute";\s*calls\s+(\d+);'
                         r'\s*totalTime\s+([0-9.eE+-]+);', prof):
        calls += int(m.group(1))
        execute += float(m.group(2))
    if calls == 0:
        sys.exit(f"{case}: no functionObject::fibers::execute in {profiles[-1]}")
cost = re.search(r"cost per segment-step over.*", log)
with open(results, "a") as out:
    out.write(f"{kind} {cpu} {execute} {steps} {calls}\n")
line = f"{kind:8s} run {i}: {steps} steps, CPU {cpu:7.2f} s"
if kind != "none":
    line += f", execute() {execute:7.3f} s in {calls} calls ({1e3 * execute / calls:.3f} ms per step)"
print(line)
if cost:
    print("    " + cost.group(0))
EOP
}

echo "tutorials/shearBox/rigid, pisoFoam, endTime $end s, $runs interleaved runs of each kind; $lib"
for i in $(seq 1 "$runs"); do
    for kind in none implicit explicit; do
        run "$kind" "$i"
    done
done

python3 - "$results" <<'EOP'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    kind, cpu, execute, steps, calls = line.split()
    rows.setdefault(kind, []).append((float(cpu), float(execute)))
med = {k: (statistics.median(c for c, _ in v), statistics.median(e for _, e in v)) for k, v in rows.items()}
none = med["none"][0]
print("medians:")
for k in ("none", "implicit", "explicit"):
    cpu, execute = med[k]
    spread = [c for c, _ in rows[k]]
    line = f"  {k:8s} CPU {cpu:7.2f} s (runs {min(spread):.2f} to {max(spread):.2f})"
    if k != "none":
        line += f", added {cpu - none:6.3f} s, execute() {execute:.3f} s"
    print(line)
ai, ae = med["implicit"][0] - none, med["explicit"][0] - none
print(f"explicit / implicit: execute() {med['explicit'][1] / med['implicit'][1]:.1f} x,"
      f" added CPU time {ae / ai if ai > 0 else float('inf'):.1f} x"
      f" ({ae:.3f} s / {ai:.3f} s)")
EOP
