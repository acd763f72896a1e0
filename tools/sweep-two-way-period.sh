#!/usr/bin/env bash
# A rigid fibre's Jeffery orbit in shear, two-way, at several meshes: the half period (the time
# between two successive passes of the fibre's axis through -90 degrees from the flow direction,
# T/2: the axis' angle repeats modulo 180 degrees) against Jeffery's T/2 = pi (r_e + 1/r_e)/gamma
# for Cox's equivalent aspect ratio r_e = 1.24 r / sqrt(ln r), which the one-way fibre follows;
# one-way, two-way corrected (the default drag) and two-way uncorrected. Unlike the flip
# (tools/sweep-two-way-flip.sh, which lasts about 2/gamma whatever r_e is) the period is
# dominated by the slow turn through the flow direction, whose length is set by r_e.
# Prints a table and writes it to WORK/table. A sweep of its own, not a test.
#
#   tools/sweep-two-way-period.sh [--cells-per-length "4 8"] [--aspect "20 180"]
#       [--step "16"] [--box 4] [--segments 10] [--couplings "oneWay corrected uncorrected"]
#       [--margin 1.06] [--flow-angle 0] [--offset 0] [--work DIR]
#
#   --cells-per-length  K = L/dx, cubic cells
#   --aspect            r = L/d; 180 is the paper's rigid fibre (L 1.40 mm, d 7.8 um, Andric et
#                       al. 2013, Table 1), scaled here to L 1 mm, d L/180
#   --step              nu dt/dx^2; PISO with 4 correctors up to 16, 8 above (PISO with too few
#                       correctors grows a period-2 oscillation at large nu dt/dx^2,
#                       docs/two-way.md)
#   --box               the cube's side in fibre lengths (the walls at +-box/2 L slow the
#                       two-way fibre)
#   --offset            the fibre's centre moved by this fraction of a cell in x, y and z from
#                       the middle of the box (a mesh point there): 0.5 puts it at a cell centre
#   --flow-angle        the flow's direction in the walls' plane, degrees from x (towards z):
#                       the same shear at an angle to the grid (the fibre's orbit turns with it)
#   --segments          the fibre's segments; two-way wants them no longer than about half a
#                       cell (docs/two-way.md), which 10 are up to L/dx 5, and the core wants
#                       them at least 2 d long (at r 20 no more than 10)
#
# The flow: plane Couette flow (tw_couette in tests/e2e/two_way_case.sh), shear rate 10/s,
# nu 1e-4, rho 1000 (Re = gamma L^2/nu = 0.1), started in its linear profile. The fibre: L 1 mm,
# neutrally buoyant, at the middle, in the shear plane at -45 degrees, as stiff in
# bending as the flip's (E d^4 that of E 1e12 at d 50 um). It runs to the first pass through
# -90 degrees plus 1.06 x Jeffery's T/2 (--margin to change it).
# The cost: K^2/(16 Re) x (16/step) fluid steps per strain unit, T/2 is 45 strain units at r 20
# and 308 at r 180, on (box K)^3 cells. On this machine (2 cores, shared) a run of r 20 at K 4
# took 15 s at step 64 and 30 s at 16, of r 180 at K 4 1 and 3 min, of r 20 at K 8 (step 64)
# 8 min; at K 16 a step takes 14 s (step 64), so that r 20 would take 7 h a run.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ks="4 8"
aspects="20 180"
steps="16"
box=4
couplings="oneWay corrected uncorrected"
margin=1.06
segments=10
flow_angle=0
offset=0
work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cells-per-length) ks=$2; shift 2 ;;
        --aspect) aspects=$2; shift 2 ;;
        --step) steps=$2; shift 2 ;;
        --box) box=$2; shift 2 ;;
        --couplings) couplings=$2; shift 2 ;;
        --margin) margin=$2; shift 2 ;;
        --segments) segments=$2; shift 2 ;;
        --flow-angle) flow_angle=$2; shift 2 ;;
        --offset) offset=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1 (--cells-per-length, --aspect, --step, --box, --segments, --couplings, --margin, --work)" >&2
           exit 2 ;;
    esac
done
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
tw_sweep_start "$ROOT" period "$work"
export NU=1e-4
export PYTHONPATH="$ROOT/tools${PYTHONPATH:+:$PYTHONPATH}"

# run R K STEP COUPLING: one case, named after them; appends its row to table
run() {
    local r=$1 k=$2 s=$3 coupling=$4 d="r$1_k$2_s$3_b${box}_n${segments}_a${flow_angle}_o${offset}_$4"
    local dt end fibre start direction profile=linear
    # At an angle to the grid the flow starts from rest (the linear profile is along x); the
    # gap's slowest mode decays in (box L)^2/(pi^2 nu), 0.016 s at box 4, long before the first
    # pass through -90 degrees
    [ "$flow_angle" = 0 ] || profile=rest
    tw_couette "$d" "$k" "$box" "$profile"
    if [ "$flow_angle" != 0 ]; then
        python3 - "$d/0/U" "$flow_angle" <<'PY'
import math, re, sys
path, a = sys.argv[1], math.radians(float(sys.argv[2]))
t = open(path).read()
def turned(m):
    u = float(m.group(1))
    return f"uniform ({u * math.cos(a)!r} 0 {u * math.sin(a)!r})"
t, n = re.subn(r"uniform \((-?[0-9.e+-]+) 0 0\)", turned, t)
assert n == 3, n  # the internal field and the two walls
open(path, "w").write(t)
PY
    fi
    direction=$(python3 -c "
import math
a = math.radians($flow_angle)
h = math.sqrt(0.5)
print(repr(h * math.cos(a)), repr(-h), repr(h * math.sin(a)))")
    [ "${s%.*}" -le 16 ] || sed -i "s/PISO { nCorrectors 4;/PISO { nCorrectors 8;/" "$d/system/fvSolution"
    # the same tolerance as tw_case's, reached in about 40 iterations instead of 400 (the
    # symmetric Gauss-Seidel's) per component and step: at L/dx 8 the run takes half the time
    sed -i 's/"(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel;/"(U|UFinal)" { solver PBiCGStab; preconditioner DILU;/' \
        "$d/system/fvSolution"
    dt=$(python3 -c "print(repr($s * (1e-3 / $k) ** 2 / $NU))")
    end=$(python3 -c "
import math
from couette_orbit import cox, half_period, jeffery_time
r_e = cox($r)
print(repr(jeffery_time(r_e, math.radians(-45), math.radians(-90)) + $margin * half_period(r_e)))")
    read -r fibre <<EOF
fibers { orbit { centre ($(python3 -c "c = repr($box * 5e-4 + $offset * 1e-3 / $k); print(c, c, c)")); direction ($direction); segments $segments; diameter $(python3 -c "print(repr(1e-3 / $r))"); density 1000; youngsModulus $(python3 -c "print(repr(1e12 * ($r / 20) ** 4))"); } }
EOF
    start=$SECONDS
    tw_couette_run "$d" "$coupling" "$end" "$dt" "$fibre"
    python3 - "$d" "$r" "$k" "$s" "$box" "$segments" "$coupling" $((SECONDS - start)) "$flow_angle" >> table <<'PY'
import sys
from couette_orbit import angles, cox, crossings, half_period, mean_shear_stresslet
d, r, k, s, box, segments, coupling, seconds, flow_angle = sys.argv[1:]
times = crossings(*angles(d, float(flow_angle)), -90)
half = times[1] - times[0] if len(times) > 1 else float("nan")
stress = mean_shear_stresslet(d, times[0], times[1], float(flow_angle)) if len(times) > 1 else float("nan")
print(r, k, s, box, segments, coupling, f"{half:.5f}", f"{half / half_period(cox(float(r))):.4f}", seconds,
      f"{stress:.6e}")
PY
    tail -n 1 table
}

echo "# r L/dx nu_dt/dx^2 box/L segments coupling T/2[s] T/2/Jeffery run[s] <S_shear>[N_m]" > table
for r in $aspects; do
    for k in $ks; do
        for s in $steps; do
            for c in $couplings; do
                run "$r" "$k" "$s" "$c"
            done
        done
    done
done
python3 - $aspects <<'PY'
import sys
from couette_orbit import cox, half_period
for r in sys.argv[1:]:
    print(f"Jeffery + Cox, r {r}: r_e {cox(float(r)):.3f}, T/2 {half_period(cox(float(r))):.5f} s")
PY
# The fibre's shear stresslet over its half period against the one-way run's, which is the
# model's dilute stresslet on Jeffery's orbit (one-way the fibre keeps it to 1e-4)
python3 - table <<'PY'
import math
import sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith("#")]
one = {tuple(r[:5]): float(r[9]) for r in rows if r[5] == "oneWay"}
for r in rows:
    key = tuple(r[:5])
    if r[5] != "oneWay" and key in one:
        print(f"r {r[0]} L/dx {r[1]} {r[5]}: <S_shear> over T/2 {float(r[9]) / one[key]:.4f} x one-way's")
for r in rows:
    if r[5] == "oneWay":
        log = math.log(2 * float(r[0]))
        print(f"r {r[0]}: Batchelor's stresslet over the model's, (ln 2r - 0.807) / ln 2r = {(log - 0.807) / log:.4f}")
        break
PY
cat table
