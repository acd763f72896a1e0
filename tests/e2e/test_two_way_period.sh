#!/usr/bin/env bash
# End-to-end test: a rigid fibre's half Jeffery period in shear, one-way and two-way, at L/dx 4
# (tools/sweep-two-way-period.sh --cells-per-length 4 --aspect 20 --step 64: L 1 mm, r 20, in
# the middle of a plane Couette cell of 4 L, pisoFoam at nu dt/dx^2 = 64 with 8 correctors, the
# semi-implicit source; about 1 min). T/2 is the time between two passes through -90 degrees.
#   - One-way: within 0.3 % of Jeffery's T/2 for Cox's r_e (the sweep: 0.9999), over a whole
#     slow turn through the flow direction, which the flip tests do not reach.
#   - Two-way: today's figures, which miss the issue's goal (1 %): corrected 0.871 and
#     uncorrected 0.930 x Jeffery (docs/two-way.md). Held within 1.5 % of them, so that a
#     change of the coupling's answer shows (two-way as one-way would give 1, a correction that
#     does nothing the uncorrected figure), and in that order: corrected < uncorrected < one-way.
. "$(dirname "$0")/common.sh"
e2e_init two_way_period
e2e_need pisoFoam blockMesh python3
"$E2E_ROOT/tools/sweep-two-way-period.sh" --cells-per-length 4 --aspect 20 --step 64 --margin 1.03 \
    --work "$E2E_TMP/sweep" > "$E2E_TMP/sweep.log" 2>&1 \
    || { tail -n 20 "$E2E_TMP/sweep.log"; e2e_fail "the period sweep failed"; }
cat "$E2E_TMP/sweep.log"
python3 - "$E2E_TMP/sweep/table" <<'PY' || e2e_fail "half periods (above)"
import sys
v = {}
for line in open(sys.argv[1]):
    if not line.startswith("#"):
        row = line.split()
        v[row[5]] = float(row[7])
ok = True
def check(what, cond):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
one, cor, unc = v["oneWay"], v["corrected"], v["uncorrected"]
check(f"one-way: {one:.4f} x Jeffery + Cox (within 0.3 %)", abs(one - 1) < 0.003)
check(f"corrected: {cor:.4f} x Jeffery + Cox (0.871 within 1.5 %)", abs(cor / 0.871 - 1) < 0.015)
check(f"uncorrected: {unc:.4f} x Jeffery + Cox (0.930 within 1.5 %)", abs(unc / 0.930 - 1) < 0.015)
check("corrected < uncorrected < one-way", cor < unc < one)
sys.exit(0 if ok else 1)
PY
e2e_pass "a rigid fibre's half period: one-way within 0.3 % of Jeffery + Cox, two-way at today's figures (corrected 0.871, uncorrected 0.930)"
