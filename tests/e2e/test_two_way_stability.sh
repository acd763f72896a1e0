#!/usr/bin/env bash
# End-to-end test: a heavy fibre (100 times the mass of the fluid in the cells it crosses, d/dx
# 0.3) settling two-way (tools/sweep-two-way-stability.sh), explicit and semi-implicit source,
# at dt 0.25 and 1 ms (nu dt/dx^2 4 and 16), to t = 15 ms.
#   - Every run stable: no step-to-step oscillation, finite.
#   - The lag's time-step error: the speed at 1 ms within 1 % of that at 0.25 ms, each source
#     (docs/two-way.md: 0.15 % explicit, 0.47 % semi-implicit).
#   - The two sources agree at 0.25 ms within 0.5 % (they differ at first order in dt).
. "$(dirname "$0")/common.sh"
e2e_init two_way_stability
e2e_need pisoFoam blockMesh python3
"$E2E_ROOT/tools/sweep-two-way-stability.sh" --densities 1400000 --steps-ms "0.25 1" \
    --work "$E2E_TMP/runs" > "$E2E_TMP/sweep.log" 2>&1 \
    || { tail -n 20 "$E2E_TMP/sweep.log"; e2e_fail "the stability sweep failed"; }
cat "$E2E_TMP/sweep.log"
python3 - "$E2E_TMP/sweep.log" <<'PY' || e2e_fail "stability (above)"
import sys
runs = {}
for line in open(sys.argv[1]):
    if line.startswith("stability "):
        _, rho, source, h, verdict, speed = line.split()
        runs[(source, float(h))] = (verdict, float(speed))
ok = len(runs) == 4
for key, (verdict, _) in runs.items():
    ok = ok and verdict == "stable"
for source in ("explicit", "semiImplicit"):
    r = runs[(source, 1.0)][1] / runs[(source, 0.25)][1]
    print(f"{source}: speed at 1 ms / at 0.25 ms = {r:.5f} (within 1 %)")
    ok = ok and abs(r - 1) < 0.01
r = runs[("semiImplicit", 0.25)][1] / runs[("explicit", 0.25)][1]
print(f"semi-implicit / explicit at 0.25 ms = {r:.5f} (within 0.5 %)")
ok = ok and abs(r - 1) < 0.005
sys.exit(0 if ok else 1)
PY
e2e_pass "a fibre 100 times heavier than its cells' fluid settles stably two-way, explicit and semi-implicit, at nu dt/dx^2 up to 16; the lag's time-step error below 1 %"
