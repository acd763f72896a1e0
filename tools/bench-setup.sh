#!/usr/bin/env bash
# Time to place a generated cloud in the fiberCloud function object (the log's
# "placed N fibres (M segments) in T s"), for a few cloud sizes, in the 10^3-cell
# shear box of tutorials/shearBox/rigid. A figure-printing benchmark, not a test.
#
#   tools/bench-setup.sh [FIBRES...]     default: 15000 45000 100000 (10 segments each)
#
# FIBERFOAM_BUILD_DIR=<dir> measures the libfiberFoam.so in <dir> instead of build/.
#
# Each run is pisoFoam for one time step with writeVTK no; the cloud written to the
# start time folder is included in the run's wall time, not in the placement time.
# The solver's peak resident set is printed too: its growth from one cloud size
# to the next, divided by the added segments, is the memory per segment.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
lib="${FIBERFOAM_BUILD_DIR:-$ROOT/build}/libfiberFoam.so"
[ -f "$lib" ] || { echo "no $lib: run tools/build-adapter.sh" >&2; exit 1; }
. "$ROOT/tools/foam-env.sh"
[ $# -gt 0 ] || set -- 15000 45000 100000

work="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-bench-setup.XXXXXX")"
trap 'rm -rf "$work"' EXIT
src="$ROOT/tutorials/shearBox/rigid"
base="$work/base"
mkdir -p "$base"
cp -r "$src/0.orig" "$src/constant" "$src/system" "$base/"
dt="$(foamDictionary -entry deltaT -value "$base/system/controlDict")"
printf 'endTime %s;\n' "$dt" > "$base/system/testMode"
(cd "$base" && rm -rf 0 && cp -r 0.orig 0 && foamDictionary -expand 0.orig/U > 0/U \
    && blockMesh > log.blockMesh 2>&1)

for n in "$@"; do
    c="$work/n$n"
    cp -r "$base" "$c"
    cat > "$c/system/fiberCloud" <<EOD
fibers
{
    type            fiberCloud;
    libs            ("$lib");
    rhoInf          \$density;
    writeVTK        no;
    maxFiberFiles   0;
    fiberProperties
    {
        segments 10; length 1.4e-3; diameter 7.8e-6; density 1380; youngsModulus 2e9;
    }
    generate { number $n; seed 1; }
}
EOD
    start=$SECONDS
    # The solver's peak resident set (getrusage of the child), kB
    peak="$(cd "$c" && python3 -c '
import resource, subprocess, sys
with open("log.pisoFoam", "w") as log:
    rc = subprocess.run(["pisoFoam"], stdout=log, stderr=subprocess.STDOUT).returncode
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
sys.exit(rc)')" || { tail -n 20 "$c/log.pisoFoam"; exit 1; }
    # (a build without the placement time prints no " in T s")
    placed="$(grep -o 'placed [0-9]* fibres ([0-9]* segments)\( in [0-9.e+-]* s\)\?' "$c/log.pisoFoam")"
    echo "$placed; whole run (one step, cloud written at the start) $((SECONDS - start)) s;" \
         "peak resident set $((peak / 1024)) MB"
    rm -rf "$c"
done
