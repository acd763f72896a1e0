#!/usr/bin/env bash
# End-to-end test: a rigid fibre's half Jeffery period in the plane Couette cell of the two-way
# sweeps, one-way (tools/sweep-two-way-period.sh --cells-per-length 4 --aspect 20 --step 64
# --couplings oneWay: L 1 mm, r 20, in the middle of a cell of 4 L, pisoFoam at nu dt/dx^2 = 64
# with 8 correctors; about 20 s). T/2 is the time between two passes through -90 degrees: within
# 0.3 % of Jeffery's T/2 for Cox's r_e (the sweep: 0.9999), over a whole slow turn through the
# flow direction, which the flip tests do not reach. So the cell, its flow and the measure are
# right. The two-way half period misses the issue's goal (1 %) by 13 % at this mesh and more on
# finer ones (docs/two-way.md): it is measured by the sweep, not held here.
. "$(dirname "$0")/common.sh"
e2e_init two_way_period
e2e_need pisoFoam blockMesh python3
"$E2E_ROOT/tools/sweep-two-way-period.sh" --cells-per-length 4 --aspect 20 --step 64 --margin 1.03 \
    --couplings oneWay --work "$E2E_TMP/sweep" > "$E2E_TMP/sweep.log" 2>&1 \
    || { tail -n 20 "$E2E_TMP/sweep.log"; e2e_fail "the period sweep failed"; }
cat "$E2E_TMP/sweep.log"
one="$(python3 - "$E2E_TMP/sweep/table" <<'PY'
import sys
for line in open(sys.argv[1]):
    if not line.startswith("#"):
        row = line.split()
        if row[5] == "oneWay":
            print(row[7])
PY
)"
[ -n "$one" ] || e2e_fail "no one-way half period in the sweep's table"
python3 -c "import sys; sys.exit(0 if abs($one - 1) < 0.003 else 1)" \
    || e2e_fail "the one-way half period is $one x Jeffery + Cox (within 0.3 % expected)"
e2e_pass "a rigid fibre's half period one-way: $one x Jeffery + Cox (within 0.3 %)"
