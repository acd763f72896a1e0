#!/usr/bin/env bash
# A rigid fibre's flip in shear, two-way, at several meshes: the time it takes to turn from -45
# to -135 degrees from the flow direction, against Jeffery's orbit of the model's equivalent
# aspect ratio (Cox's r_e, which the one-way fibre follows), one-way, corrected and uncorrected.
# Prints a table. A sweep of its own, not a test.
#
#   tools/sweep-two-way-flip.sh [--cells-per-length "4 8"] [--work DIR]
#
# The flow: plane Couette flow, walls at y = 0 and 4 L moving at -U and +U (shear rate 10/s),
# cyclic in x and z, a cube of 4 L with cubic cells of L/K; nu 1e-4, rho 1000 (Re = gamma L^2/nu
# = 0.1). The fibre: L 1 mm, d 50 um (r 20, r_e 14.33), 10 segments, rigid, neutrally buoyant,
# at the middle, in the shear plane at -20 degrees. pisoFoam with 4 correctors at nu dt/dx^2 = 16
# (dt = 0.16 s / K^2), the semi-implicit source, to t = 0.55 s. The fluid starts at rest; the
# gap's slowest mode decays in (4 L)^2/(pi^2 nu) = 0.016 s, so the flow is the developed Couette
# flow long before the fibre reaches -45 degrees (about 0.25 s); the flip to -135 takes 0.2 s.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ks="4 8"
work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cells-per-length) ks=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1 (--cells-per-length, --work)" >&2; exit 2 ;;
    esac
done
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
tw_sweep_start "$ROOT" flip "$work"
export NU=1e-4

run() {
    local d=$1 k=$2 coupling=$3
    tw_couette "$d" "$k"
    tw_couette_run "$d" "$coupling" 0.55 "$(python3 -c "print(repr(0.16 / $k ** 2))")" \
        "fibers { flip { centre (0.002 0.002 0.002); direction (0.9396926207859084 -0.3420201433256687 0); segments 10; diameter 5e-5; density 1000; youngsModulus 1e12; } }"
}

for k in $ks; do
    for c in oneWay corrected uncorrected; do
        run "${c}_k$k" "$k" "$c"
    done
done
python3 - "$ROOT/tools" $ks <<'PY'
import math, sys
sys.path.insert(0, sys.argv[1])
from couette_orbit import angles, cox, crossings, jeffery_time
r_e = cox(20.0)
theory = jeffery_time(r_e, math.radians(-45), math.radians(-135))
def flip(d):
    t, th = angles(d)
    (a, *_), (b, *_) = crossings(t, th, -45), crossings(t, th, -135)
    return b - a
print(f"Jeffery (r_e {r_e:.2f}), -45 to -135 degrees: {theory:.5f} s")
for k in sys.argv[2:]:
    cells = ", ".join(f"{c} {flip(f'{c}_k{k}'):.5f} s ({flip(f'{c}_k{k}') / theory:.4f})"
                      for c in ("oneWay", "corrected", "uncorrected"))
    print(f"L/dx {k}: {cells}")
PY
