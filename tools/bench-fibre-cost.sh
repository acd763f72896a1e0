#!/usr/bin/env bash
# The time the fibre adds to pisoFoam's run in tutorials/shearBox/rigid, with
# implicit and with explicit bending: the tutorial run without the function
# object (none), with it (implicit: bending implicit, the default), with it and
# `bending explicit;` (explicit), and with implicit bending and the sampling
# forced to the mesh-wide build (meshWide: FIBERFOAM_MESH_WIDE_SAMPLING=1, the
# sampling as it was before the local build), interleaved (none, implicit,
# explicit, meshWide, none, ...) so that the load of the shared machine falls
# on all alike. A figure-printing benchmark, not a test.
#
#   tools/bench-fibre-cost.sh [--runs R] [--end T] [--fibres N] [--lib LIB]
#
#   --runs R    runs of each kind (default 3)
#   --end T     endTime, s (default 40: 800 steps of the tutorial's 0.05 s); a
#               multiple of the tutorial's writeInterval (10 s), so that the last
#               step writes the profile
#   --fibres N  the tutorial's one fibre (default 1), or N of them: its fibre list
#               replaced by `generate { number N; direction (1 0 0); }` (random
#               centres over the box less half a length, seed 1), for the cost of a
#               suspension of such fibres
#   --lib LIB   the libfiberFoam.so to measure (default build/libfiberFoam.so)
#
# Every run has OpenFOAM's profiler on (`profiling { active true; }`). Printed per
# run: the whole run's CPU time (pisoFoam's last ExecutionTime), the profiler's
# time in the function object's execute(), and the function object's own split
# (its "cost per segment-step" line). Then the medians of each kind, the added
# CPU time (with the function object minus without), execute() per step split
# into sampling, core step, bookkeeping and the rest (beside it the cloud output
# per step), and the ratios explicit / implicit
# (and meshWide / implicit, explicit / meshWide) of the added CPU time and of
# execute(), the ceiling the costs both schemes share put on explicit /
# implicit (the ratio with a core step of zero cost), and what 50 x leaves
# implicit per step beside what its output alone takes.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs=3
end=40
fibres=1
lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --end) end="$2"; shift 2 ;;
        --fibres) fibres="$2"; shift 2 ;;
        --lib) lib="$2"; shift 2 ;;
        *) echo "usage: $0 [--runs R] [--end T] [--fibres N] [--lib LIB]" >&2; exit 2 ;;
    esac
done
[[ "$fibres" =~ ^[1-9][0-9]*$ ]] || { echo "--fibres $fibres: must be a whole number >= 1" >&2; exit 2; }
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
if [ "$fibres" -gt 1 ]; then
    python3 - "$base/system/fiberCloud" "$fibres" <<'EOP' || { echo "cannot set $fibres fibres in system/fiberCloud" >&2; exit 1; }
import re, sys
path, n = sys.argv[1], sys.argv[2]
text = open(path).read()
# The tutorial's list of one fibre, `fibers { rigid { ... } }` inside the function object
listed = re.compile(r"\n    fibers\n    \{\n        rigid\n        \{\n[^}]*\}\n    \}\n")
if len(listed.findall(text)) != 1:
    sys.exit(f"{path}: the tutorial's fibre list not found once")
text = listed.sub(f"\n    generate\n    {{\n        number      {n};\n        direction   (1 0 0);\n    }}\n", text)
open(path, "w").write(text)
EOP
fi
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
    local switch=""
    case "$kind" in
        none) : > "$c/system/fiberCloud" ;;
        implicit) ;;
        explicit) sed -i 's/^\( *\)rhoInf /\1bending         explicit;\n&/' "$c/system/fiberCloud"
                  grep -q "bending *explicit;" "$c/system/fiberCloud" ;;
        meshWide) switch=1 ;;
    esac
    (cd "$c" && FIBERFOAM_MESH_WIDE_SAMPLING="$switch" pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    PYTHONPATH="$ROOT/tools" python3 - "$c" "$kind" "$i" "$results" <<'EOP'
import re, sys, pathlib
from bench_coupled import cost_fields, profile_total
case, kind, i, results = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
log = (case / "log.pisoFoam").read_text()
cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log)[-1])
steps = len(re.findall(r"^Time = ", log, re.M))
execute, calls, write = 0.0, 0, 0.0
if kind != "none":
    calls, execute = profile_total(case, "functionObject::fibers::execute")
    write = profile_total(case, "functionObject::fibers::write")[1]
    if calls == 0:
        sys.exit(f"{case}: no functionObject::fibers::execute in its last profile")
cost = re.search(r"cost per segment-step over.*", log)
# The function object's own split, per step (ms): sampling, core step, the cloud
# written at the write times, bookkeeping (us per segment-step times the segments
# of a step)
sampling = core = cloud = bookkeeping = 0.0
if cost:
    f = cost_fields(log)
    keys = ("sampling_total", "core", "cloud", "bookkeeping")
    if any(f[k] is None for k in keys + ("sampled", "steps")):
        sys.exit(f"{case}: cannot read the cost line: {cost.group(0)}")
    per_step = f["sampled"] / f["steps"] * 1e-3
    sampling, core, cloud, bookkeeping = (f[k] * per_step for k in keys)
with open(results, "a") as out:
    out.write(f"{kind} {cpu} {execute} {steps} {calls} {sampling} {core} {write} {cloud} {bookkeeping}\n")
line = f"{kind:8s} run {i}: {steps} steps, CPU {cpu:7.2f} s"
if kind != "none":
    line += (f", execute() {execute:7.3f} s in {calls} calls ({1e3 * execute / calls:.3f} ms per step),"
             f" write() {write:.3f} s")
print(line)
if cost:
    print("    " + cost.group(0))
EOP
}

echo "tutorials/shearBox/rigid with $fibres fibre(s), pisoFoam, endTime $end s, $runs interleaved runs of each kind; $lib"
for i in $(seq 1 "$runs"); do
    for kind in none implicit explicit meshWide; do
        run "$kind" "$i"
    done
done

python3 - "$results" <<'EOP'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    kind, cpu, execute, steps, calls, sampling, core, write, cloud, bookkeeping = line.split()
    runs.setdefault(kind, []).append({
        "cpu": float(cpu), "execute": float(execute), "write": float(write),
        # ms per step
        "step": 1e3 * float(execute) / int(calls) if int(calls) else 0.0,
        "sampling": float(sampling), "core": float(core), "cloud": float(cloud),
        "bookkeeping": float(bookkeeping), "calls": int(calls)})
def med(kind, key):
    return statistics.median(r[key] for r in runs[kind])
none = med("none", "cpu")
print("medians:")
for k in ("none", "implicit", "explicit", "meshWide"):
    cpus = [r["cpu"] for r in runs[k]]
    line = f"  {k:8s} CPU {med(k, 'cpu'):7.2f} s (runs {min(cpus):.2f} to {max(cpus):.2f})"
    if k != "none":
        line += (f", added {med(k, 'cpu') - none:6.3f} s; profiler: execute() {med(k, 'execute'):.3f} s,"
                 f" write() {med(k, 'write'):.3f} s")
    print(line)
# The profiler does not see the last step's execute() (its figures are written
# with the last time folder), and so not the cloud written then, which the
# function object's own cloud timer counts: the cloud is printed beside the
# split, not taken out of it.
print("execute() per step (ms) = sampling + core step + bookkeeping (segment centres, hand-over, flow"
      " arrays) + the rest (the log line, the cloud at the write times the profiler saw); and the"
      " cloud per step over all write times:")
for k in ("implicit", "explicit", "meshWide"):
    parts = [med(k, key) for key in ("sampling", "core", "bookkeeping")]
    e = med(k, "step")
    print(f"  {k:8s} {e:.4f} = " + " + ".join(f"{p:.4f}" for p in parts)
          + f" + {e - sum(parts):.4f}; cloud {med(k, 'cloud'):.4f}")
def ratios(a, b, what):
    added_a, added_b = med(a, "cpu") - none, med(b, "cpu") - none
    both = lambda k: med(k, "execute") + med(k, "write")
    cpu = f"{added_a / added_b:.1f} x" if added_b > 0 else "undefined (no added time measured)"
    print(f"{a} / {b} ({what}): execute() {med(a, 'execute') / med(b, 'execute'):.1f} x,"
          f" execute() + write() {both(a) / both(b):.1f} x,"
          f" added CPU time {cpu} ({added_a:.3f} s / {added_b:.3f} s)")
ratios("explicit", "implicit", "the goal: at least 50 x")
# The ceiling the costs both schemes share put on that ratio: the explicit run's
# execute() + write() over the implicit run's without its core step (sampling,
# segment centres, log line, series rows, cloud output, bookkeeping), the ratio
# a core step of zero cost would give
explicit_both = med("explicit", "execute") + med("explicit", "write")
calls = statistics.median(r["calls"] for r in runs["implicit"])
shared = (med("implicit", "execute") + med("implicit", "write")
          - med("implicit", "core") * 1e-3 * calls)
print(f"explicit / implicit with a core step of zero cost (the shared costs' ceiling): execute() + write()"
      f" {explicit_both / shared:.1f} x ({explicit_both:.3f} s / {shared:.3f} s shared)")
# What 50 x leaves implicit bending per step in all, beside what the output alone
# takes (the time series rows in write() and the cloud at the write times, which
# both schemes write alike), us per step
budget = 1e6 * explicit_both / 50 / calls
rows = 1e6 * med("implicit", "write") / calls
cloud = 1e3 * med("implicit", "cloud")
print(f"the 50 x goal leaves implicit {budget:.1f} us per step in all; its output alone (time series"
      f" rows {rows:.1f} + cloud {cloud:.1f}) takes {rows + cloud:.1f} us per step")
ratios("meshWide", "implicit", "mesh-wide against local sampling, implicit bending")
ratios("explicit", "meshWide", "the ratio with the mesh-wide sampling")
EOP
