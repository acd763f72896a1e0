#!/usr/bin/env bash
# End-to-end test: a rigid fibre's half Jeffery period in the plane Couette cell of the two-way
# sweeps, one-way and two-way (tools/sweep-two-way-period.sh --cells-per-length 4 --aspect 20
# --step 64 --couplings "oneWay corrected": L 1 mm, r 20, in the middle of a cell of 4 L,
# pisoFoam at nu dt/dx^2 = 64 with 8 correctors; about 20 s). T/2 is the time between two
# passes through -90 degrees, over a whole slow turn through the flow direction, which the flip
# tests do not reach. One-way within 0.3 % of Jeffery's T/2 for Cox's r_e (the sweep: 0.9999):
# the cell, its flow and the measure are right. Two-way (the default drag) within 1 %, the
# issue's goal (the sweep: 0.9971). Near the flow direction the fibre turns at gamma/(r_e^2+1)
# only, so any rotation the fluid gets from the fibre's own forces shows: with the segments'
# torques left out of what is spread (the core's step/carried_moments.rs) T/2 was 0.8714.
. "$(dirname "$0")/common.sh"
e2e_init two_way_period
e2e_need pisoFoam blockMesh python3
"$E2E_ROOT/tools/sweep-two-way-period.sh" --cells-per-length 4 --aspect 20 --step 64 --margin 1.03 \
    --couplings "oneWay corrected" --work "$E2E_TMP/sweep" > "$E2E_TMP/sweep.log" 2>&1 \
    || { tail -n 20 "$E2E_TMP/sweep.log"; e2e_fail "the period sweep failed"; }
cat "$E2E_TMP/sweep.log"
# half_period COUPLING: T/2 over Jeffery + Cox from the sweep's table
half_period() {
    python3 - "$E2E_TMP/sweep/table" "$1" <<'PY'
import sys
for line in open(sys.argv[1]):
    if not line.startswith("#"):
        row = line.split()
        if row[5] == sys.argv[2]:
            print(row[7])
PY
}
one="$(half_period oneWay)"
two="$(half_period corrected)"
[ -n "$one" ] && [ -n "$two" ] || e2e_fail "no one-way or two-way half period in the sweep's table"
python3 -c "import sys; sys.exit(0 if abs($one - 1) < 0.003 else 1)" \
    || e2e_fail "the one-way half period is $one x Jeffery + Cox (within 0.3 % expected)"
python3 -c "import sys; sys.exit(0 if abs($two - 1) < 0.01 else 1)" \
    || e2e_fail "the two-way half period is $two x Jeffery + Cox (within 1 % expected)"
e2e_pass "a rigid fibre's half period: one-way $one, two-way $two x Jeffery + Cox (within 0.3 % and 1 %)"
