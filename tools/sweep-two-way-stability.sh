#!/usr/bin/env bash
# Stability of the two-way source under heavy loading: a thick, heavy fibre settling two-way,
# with the explicit and the semi-implicit source, at several time steps. Prints a line per run;
# tests/e2e/test_two_way_stability.sh runs a few and checks them.
#
#   tools/sweep-two-way-stability.sh [--densities "14000 1400000 14000000"] [--steps-ms "0.25 0.5 1"]
#                                    [--sources "explicit semiImplicit"] [--work DIR]
#
# The case: a closed cube of 4 mm, 16^3 cubic cells (dx 0.25 mm), nu 1e-3, fluid density 1000.
# The fibre: L 1 mm, d 75 um (d/dx 0.3), 6 segments, rigid, along (1 0.2 0.3), gravity -y. At
# density 14000 its mass equals that of the fluid in the cells it crosses (L dx^2 rho); the
# density list scales that loading. pisoFoam with 4 correctors (nu dt/dx^2 is 16 at 1 ms; above,
# PISO's own splitting oscillates), to t = 15 ms (28 e-folds of the box's slowest mode; the
# fibres at their terminal speed). The speed is the centre's y speed in the last step.
#
# A fluid cell of mass M coupled to a segment of mass m by a drag zeta over a step h: the
# explicit source (the force of the step before) multiplies the slip by (1 - h zeta/M)/(1 +
# h zeta/m), unstable when h zeta (1/M - 1/m) > 2, which needs m > M; the semi-implicit source
# by 1/((1 + h zeta/m)(1 + h zeta/M)), stable at any step. The spreading shares a segment's
# force among the cells about it, so M is several cells' mass.
#
# Output: "stability DENSITY SOURCE DT verdict speed" with verdict oscillating (over the last 8
# steps the speed's changes alternate in sign and grow), failed (the solver stopped, or a speed
# that is not finite) or stable.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
densities="14000 1400000 14000000"
steps_ms="0.25 0.5 1"
sources="explicit semiImplicit"
work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --densities) densities=$2; shift 2 ;;
        --steps-ms) steps_ms=$2; shift 2 ;;
        --sources) sources=$2; shift 2 ;;
        --work) work=$2; shift 2 ;;
        *) echo "unknown option $1 (--densities, --steps-ms, --sources, --work)" >&2; exit 2 ;;
    esac
done
# shellcheck source=../tests/e2e/two_way_case.sh
. "$ROOT/tests/e2e/two_way_case.sh"
tw_sweep_start "$ROOT" stability "$work"
end_ms=15
for rho in $densities; do
    for source in $sources; do
        for h in $steps_ms; do
            d="rho${rho}_${source}_$h"
            dt=$(python3 -c "print(repr($h * 1e-3))")
            tw_case "$d" 16 0.004 "(1 1 1)" wall
            sed -i "s/PISO { nCorrectors 2;/PISO { nCorrectors 4;/" "$d/system/fvSolution"
            steps=$(python3 -c "print(round($end_ms / $h))")
            tw_control "$d" "$(python3 -c "print(repr($end_ms * 1e-3))")" "$dt" "$steps" \
                "fibers { heavy { centre (0.0020371 0.0020213 0.0019877); direction (1 0.2 0.3); segments 6; diameter 7.5e-5; density $rho; youngsModulus 1e12; } }" \
                "coupling twoWay;"
            if [ "$source" = semiImplicit ]; then
                tw_fvoptions "$d" "semiImplicit yes;"
            else
                tw_fvoptions "$d" "semiImplicit no;"
            fi
            set +e
            (cd "$d" && blockMesh > log.blockMesh 2>&1 && pisoFoam > log.pisoFoam 2>&1)
            rc=$?
            set -e
            python3 - "$d" "$rho" "$source" "$h" "$rc" <<'PY'
import math, os, sys
d, rho, source, h, rc = sys.argv[1:]
path = d + "/postProcessing/fibers/0/fiber0.dat"
rows = [l.split() for l in open(path) if not l.startswith("#")] if os.path.exists(path) else []
t = [float(r[0]) for r in rows]
y = [float(r[10]) for r in rows]
v = [-(y[i] - y[i - 1]) / (t[i] - t[i - 1]) for i in range(1, len(y))]
if rc != "0" or len(v) < 9 or not all(math.isfinite(x) for x in v):
    verdict, speed = "failed", float("nan")
else:
    speed = v[-1]
    # A step-to-step oscillation: the changes alternate in sign and grow
    dv = [v[i] - v[i - 1] for i in range(len(v) - 8, len(v))]
    alternating = all(dv[i] * dv[i - 1] < 0 for i in range(1, len(dv)))
    growing = abs(dv[-1]) > abs(dv[-5]) and abs(dv[-1]) > 1e-6 * abs(speed)
    verdict = "oscillating" if alternating and growing else "stable"
print(f"stability {rho} {source} {h} {verdict} {speed!r}")
PY
        done
    done
done
