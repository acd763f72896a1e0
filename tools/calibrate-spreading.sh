#!/usr/bin/env bash
# The width of the two-way spreading on a mesh of cubic cells, measured with real pisoFoam
# runs: the velocity a line of force induces on the mesh on itself (each segment's force spread
# with the transpose of the cellPoint interpolation, the finite-volume Stokes operator, sampled
# back with the interpolation), written as the radius R of the rigid cylinder that moves as
# the line does. rust-core/fiber/src/drag_two_way.rs takes SPREADING_RADIUS_PER_CELL (R / dx)
# from it.
#
#   tools/calibrate-spreading.sh [--cells N] [--segments-per-cell S]
#
#   --cells N               N^3 cells in the periodic box (default 16)
#   --segments-per-cell S   segments per cell length along the line (default 4)
#
# The line: a straight fibre as long as the periodic cube (N cells of dx = 0.5 mm), so that with
# its periodic images it is an infinite line, d = 10 um, density 8000 in a fluid of 1000 and
# nu 1e-3, settling under gravity (-y) across its axis (along z) and along it (along y). Once
# one-way (its speed v1 in the fluid at rest) and once two-way with the whole fibre's drag
# (selfInteraction uncorrected), where it moves at v1 + u_self + U_mean, U_mean the fluid's
# mean (the net force accelerates a periodic box's fluid) from a volFieldValue: u_self = v2 -
# v1 - U_mean, means over the last 10 of 80 steps of 0.5 ms (the disturbance's slowest mode
# decays in nu (2 pi / N dx)^2 = 1.6 ms at N = 16). A square array of period l of rigid
# cylinders of radius R, force f per length, moves relative to the mean at
# f/(4 pi eta) (ln(l/R) - 1.3105) across and twice that along (Hasimoto 1959; Drummond & Tahir
# 1984), so R = l exp(-(4 pi eta u_self/f + 1.3105)) across and l exp(-(2 pi eta u_self/f +
# 1.3105)) along. The line is placed through cell centres, face centres, edges and three other
# points of the cross-section; the table gives R/dx at each, then the mean of u_self over the
# offsets (a fibre crosses cells at every offset) as R/dx.
#
# A point force (a one-segment fibre) is not used: its self-mobility changes fourfold with its
# place in a cell (at the cell centre the cellPoint weights put all of it on the cell value),
# and a line of forces closer than a cell does not see that: the line is what the drag needs.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cells=16
per_cell=4
while [ $# -gt 0 ]; do
    case "$1" in
        --cells) cells=$2; shift 2 ;;
        --segments-per-cell) per_cell=$2; shift 2 ;;
        *) echo "unknown option $1 (--cells N, --segments-per-cell S)" >&2; exit 2 ;;
    esac
done
# shellcheck source=/dev/null
. "$ROOT/tools/foam-env.sh"
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
export LD_LIBRARY_PATH="${FIBERFOAM_BUILD_DIR:-$ROOT/build}${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
work=$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-calibrate.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export NU=1e-3
dx=0.0005
side=$(python3 -c "print($cells * $dx)")
segments=$((cells * per_cell))
# Offsets of the line in its cross-section from the cell vertex at the box's middle, in cells
offsets="0.5,0.5 0.5,0 0,0.5 0,0 0.1,0.37 0.4,0.05 0.23,0.71"
mean_u='meanU { type volFieldValue; libs (fieldFunctionObjects); fields (U); operation volAverage; regionType all; writeFields false; log false; }'
k=0
for dir in across along; do
    for off in $offsets; do
        centre=$(python3 -c "
m = $cells * $dx / 2; a, b = [$off]
x = m + a * $dx
print('(%r %r %r)' % ((x, m + b * $dx, m) if '$dir' == 'across' else (x, m, m + b * $dx)))")
        [ "$dir" = across ] && axis="(0 0 1)" || axis="(0 1 0)"
        fibre="fibers { line { centre $centre; direction $axis; segments $segments; length $side; diameter 1e-5; youngsModulus 1e12; } }"
        for c in oneWay twoWay; do
            d="l${k}_$c"
            tw_case "$d" "$cells" "$side" "(1 1 1)" periodic
            extra="coupling $c;"
            [ "$c" = twoWay ] && extra="coupling twoWay; selfInteraction uncorrected;"
            tw_control "$d" 0.04 0.0005 80 "$fibre" "$extra"
            sed -i "/^functions\$/{n;s/^{\$/{ $mean_u/}" "$d/system/controlDict"
            [ "$c" = oneWay ] || tw_fvoptions "$d"
            (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
                || { tail -n 20 "$d/log.pisoFoam"; echo "$d: pisoFoam failed" >&2; exit 1; }
        done
        echo "$k $dir $off" >> lines
        k=$((k + 1))
    done
done
python3 - "$cells" "$dx" <<'PY'
import math, sys
cells, dx = int(sys.argv[1]), float(sys.argv[2])
mu, box = 1000 * 1e-3, cells * dx
f = (8000 - 1000) * math.pi / 4 * 1e-5**2 * 9.81     # weight per length, N/m
def speed(d):
    rows = [l.split() for l in open(d + "/postProcessing/fibers/0/fiber0.dat") if not l.startswith("#")]
    t = [float(r[0]) for r in rows]
    y = [float(r[10]) for r in rows]
    return -(y[-1] - y[-11]) / (t[-1] - t[-11])
def mean_fluid(d):
    rows = [l.split() for l in open(d + "/postProcessing/meanU/0/volFieldValue.dat") if not l.startswith("#")]
    return -sum(float(r[2].strip("()")) for r in rows[-10:]) / 10
def radius(direction, u_self):
    k = 4 * math.pi if direction == "across" else 2 * math.pi
    return box * math.exp(-(k * mu * u_self / f + 1.3105))
selfs = {"across": [], "along": []}
print(f"{'line':>7} {'offset':>10} {'v1 m/s':>12} {'u_self m/s':>12} {'U_mean m/s':>12} {'R/dx':>8}")
for line in open("lines"):
    k, direction, off = line.split()
    v1 = speed(f"l{k}_oneWay")
    um = mean_fluid(f"l{k}_twoWay")
    u_self = speed(f"l{k}_twoWay") - v1 - um
    selfs[direction].append(u_self)
    print(f"{direction:>7} {off:>10} {v1:12.5e} {u_self:12.5e} {um:12.5e} {radius(direction, u_self) / dx:8.4f}")
for direction, us in selfs.items():
    m = sum(us) / len(us)
    rs = [radius(direction, u) / dx for u in us]
    print(f"R/dx {direction}: {radius(direction, m) / dx:.4f} (the mean u_self; offsets {min(rs):.4f} to {max(rs):.4f})")
PY
