#!/usr/bin/env bash
# A rigid fibre settling two-way in a closed box, at several meshes: its speed against the
# one-way speed (slender-body theory in an unbounded fluid at rest, the model's), with the
# self-interaction corrected (the default) and uncorrected (the whole fibre's drag, its
# self-interaction counted twice). Prints a table; tests/e2e/test_two_way_settling.sh runs
# it at L/dx 4 and 8 and checks it.
#
#   tools/sweep-two-way-settling.sh [--cells-per-length "4 8 16"] [--boxes "8"]
#                                   [--segments-per-cell S] [--work DIR]
#
#   --cells-per-length K   L/dx of the cubic cells about the fibre (default "4 8 16")
#   --boxes B              box sides in fibre lengths (default "4"); with two or more, the
#                          corrected speed at the first K is also extrapolated to an unbounded
#                          fluid as v(l) = v_inf (1 - c L/l) from the two largest boxes
#   --segments-per-cell S  segments per cell length (default 4; docs/two-way.md)
#   --min-steps S          at least S time steps (default 20)
#   --work DIR             keep the cases in DIR (default a temporary folder, removed)
#
# The fibre: L 1 mm, d 5 um (L/d 200), density 8000 in a fluid of 1000 with nu 1e-3, gravity
# -y, rigid (E 1e12), along (1 0.2 0.3) so that it crosses the cells at many offsets, at the
# middle of a box of B L with cells of L/K in the middle 2 L, growing by at most 15 % to the
# walls (tw_settling_case). pisoFoam with 4 correctors at dt = 1 ms (4/K)^2 (nu dt/dx^2 = 16:
# beyond it PISO's splitting grows a period-2 oscillation, under a constant force too), over 8
# e-folds of the box's slowest mode (at least 20 steps), the fibres' force semi-implicit; the
# speed is the centre's y speed over the last fifth of the steps.
# Output lines: "settling K B coupling speed ratio" (ratio to one-way), then a summary.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ks="4 8 16"
boxes="4"
per_cell=4
min_steps=20
work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cells-per-length) ks=$2; shift 2 ;;
        --boxes) boxes=$2; shift 2 ;;
        --segments-per-cell) per_cell=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        --min-steps) min_steps=$2; shift 2 ;;
        *) echo "unknown option $1 (--cells-per-length, --boxes, --segments-per-cell, --min-steps, --work)" >&2
           exit 2 ;;
    esac
done
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
tw_sweep_start "$ROOT" settling "$work"

run() {
    local d=$1 k=$2 box=$3 coupling=$4
    local centre segments extra timing
    centre=$(python3 -c "h = $box * 1e-3 / 2; print('(%r %r %r)' % (h + 3.71e-5, h + 2.13e-5, h - 1.23e-5))")
    segments=$((k * per_cell))
    extra="coupling $coupling;"
    case "$coupling" in
        corrected) extra="coupling twoWay;" ;;
        uncorrected) extra="coupling twoWay; selfInteraction uncorrected;" ;;
    esac
    tw_settling_case "$d" "$k" "$box"
    # nu dt/dx^2 = 16 at every mesh: beyond it PISO's splitting grows a period-2 oscillation
    # (under a constant force as well); 4 correctors hold it there
    sed -i "s/PISO { nCorrectors 2;/PISO { nCorrectors 4;/" "$d/system/fvSolution"
    # dt, steps: 8 e-folds of the box's slowest mode, nu 3 pi^2 / (B L)^2, at least 20 steps
    timing=$(python3 -c "
import math
dt = 1e-3 * (4 / $k) ** 2
t = 8 * ($box * 1e-3) ** 2 / (3 * math.pi ** 2 * 1e-3)
n = max($min_steps, math.ceil(t / dt))
print(repr(dt), n, repr(n * dt))")
    read -r dt steps end <<< "$timing"
    tw_control "$d" "$end" "$dt" "$steps" \
        "fibers { settling { centre $centre; direction (1 0.2 0.3); segments $segments; diameter 5e-6; youngsModulus 1e12; } }" \
        "$extra"
    [ "$coupling" = oneWay ] || tw_fvoptions "$d" "semiImplicit yes;"
    (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$d/log.pisoFoam" >&2; echo "$d: pisoFoam failed" >&2; exit 1; }
    echo "$steps" > "$d/steps"
}
speed() {
    python3 - "$1" "$(cat "$1/steps")" <<'PY'
import sys
rows = [l.split() for l in open(sys.argv[1] + "/postProcessing/fibers/0/fiber0.dat") if not l.startswith("#")]
t, y = [float(r[0]) for r in rows], [float(r[10]) for r in rows]
k = max(1, int(sys.argv[2]) // 5)
print(repr(-(y[-1] - y[-1 - k]) / (t[-1] - t[-1 - k])))
PY
}

first_k=${ks%% *}
first_box=${boxes%% *}
run "oneWay_k${first_k}_b$first_box" "$first_k" "$first_box" oneWay
one=$(speed "oneWay_k${first_k}_b$first_box")
echo "settling $first_k $first_box oneWay $one 1"
for box in $boxes; do
    for k in $ks; do
        [ "$box" = "$first_box" ] || [ "$k" = "$first_k" ] || continue
        for c in corrected uncorrected; do
            [ "$box" = "$first_box" ] || [ "$c" = corrected ] || continue
            d="${c}_k${k}_b$box"
            run "$d" "$k" "$box" "$c"
            v=$(speed "$d")
            echo "settling $k $box $c $v $(python3 -c "print(repr($v / $one))")"
        done
    done
done | tee table
python3 - "$boxes" "$first_k" <<'PY'
import sys
boxes = [float(b) for b in sys.argv[1].split()]
k0 = sys.argv[2]
rows = [l.split() for l in open("table")]
for c in ("corrected", "uncorrected"):
    r = [(int(x[1]), float(x[5])) for x in rows if x[3] == c and float(x[2]) == boxes[0]]
    print(c + ": " + ", ".join(f"L/dx {k}: {v:.4f}" for k, v in r) + " x one-way"
          + (f"; largest / smallest {max(v for _, v in r) / min(v for _, v in r):.4f}" if r else ""))
if len(boxes) > 1:
    v = {float(x[2]): float(x[5]) for x in rows if x[3] == "corrected" and x[1] == k0}
    l1, l2 = sorted(boxes)[-2:]
    inf = (l2 * v[l2] - l1 * v[l1]) / (l2 - l1)
    print(f"corrected at L/dx {k0}, unbounded (from boxes {l1:g} L and {l2:g} L): {inf:.4f} x one-way")
PY
