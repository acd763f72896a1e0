#!/usr/bin/env bash
# End-to-end test: a rigid fibre settling two-way, at L/dx 4 and 8 (tools/sweep-two-way-settling.sh:
# L 1 mm, d 5 um, density 8000 in a fluid of 1000 with nu 1e-3, oblique, in the middle of a
# closed box of 4 L, cubic cells of L/K over the middle 2 L; pisoFoam at nu dt/dx^2 = 16 with 4
# correctors, semi-implicit source).
#   - Corrected (the default): the speed does not depend on the mesh: L/dx 8 within 2 % of
#     L/dx 4 (docs/two-way.md: 16 too, in the sweep), and slower than one-way (slender-body
#     theory unbounded) by the box's wall effect, between 0 and 15 % at 4 L (docs/two-way.md
#     extrapolates it from boxes of 4 and 8 L).
#   - Uncorrected (the whole fibre's drag, its self-interaction counted twice): faster than
#     one-way, and by more on the finer mesh (at least 5 % more at L/dx 8 than at 4), so that
#     the test fails if the correction does nothing.
. "$(dirname "$0")/common.sh"
e2e_init two_way_settling
e2e_need pisoFoam blockMesh python3
"$E2E_ROOT/tools/sweep-two-way-settling.sh" --cells-per-length "4 8" --boxes 4 \
    --work "$E2E_TMP/sweep" > "$E2E_TMP/sweep.log" 2>&1 \
    || { tail -n 20 "$E2E_TMP/sweep.log"; e2e_fail "the settling sweep failed"; }
cat "$E2E_TMP/sweep.log"
python3 - "$E2E_TMP/sweep/table" <<'PY' || e2e_fail "settling speeds (above)"
import sys
v = {}
for line in open(sys.argv[1]):
    _, k, _, c, _, ratio = line.split()
    v[(int(k), c)] = float(ratio)
ok = True
def check(what, cond):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
c4, c8 = v[(4, "corrected")], v[(8, "corrected")]
u4, u8 = v[(4, "uncorrected")], v[(8, "uncorrected")]
check(f"corrected, L/dx 8 against 4: {c8 / c4:.4f} (within 2 %)", abs(c8 / c4 - 1) < 0.02)
for k, c in ((4, c4), (8, c8)):
    check(f"corrected, L/dx {k}: {c:.4f} x one-way (the wall slows it by 0 to 15 %)", 0.85 < c < 1.0)
check(f"uncorrected: {u4:.4f} and {u8:.4f} x one-way, faster than one-way", u4 > 1 and u8 > 1)
check(f"uncorrected, L/dx 8 against 4: {u8 / u4:.4f} (the double counting grows: > 1.05)", u8 / u4 > 1.05)
sys.exit(0 if ok else 1)
PY
e2e_pass "two-way settling speed mesh-independent with the corrected drag (L/dx 4 and 8 within 2 %), growing with L/dx uncorrected"
