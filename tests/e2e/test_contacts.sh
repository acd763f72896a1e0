#!/usr/bin/env bash
# End-to-end test: contacts between fibres in OpenFOAM (the 'contacts' dictionary), under
# uncoupledFiberFoam in the exact steady shear of shearBox/rigid (gamma 4.69/s; cyclic in x and
# z, walls at y = +-5 mm). Two straight rigid fibres along z (L 1 mm, d 50 um, 4 segments)
# approach in x with their axes h = d/2 apart in y and pass each other:
# - frictionless hard contact (model constraint, tolerance 1e-5 d): they leave each other one
#   diameter apart in y (docs/contacts.md: the final offset is d whatever h < d), within 1 %,
#   never overlapping by more than 1e-3 d at any step (the series' minGap; its contacts column
#   counts the steps in contact); the log reports the
#   periodic box the contacts are looked for in (10 mm in x and z from the cyclic pairs, three
#   times the span in y), and warns that the walls (rebound) are left out of the contact solve;
# - without contacts they pass through each other at their offset h (the test fails if the
#   contacts do nothing);
# - bad entries stop the run with a message that names the entry: kineticFriction above
#   staticFriction, a misspelt entry, the repulsive model without its shearRate.
# Decomposed runs: test_contacts_parallel.sh.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/contacts_case.sh"
e2e_init contacts
e2e_need blockMesh postProcess python3
e2e_tracker
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
d=5e-5

# case DIR CONTACTS: the rigid tutorial with the two fibres, deltaT 5 ms to t = 6 s, every step
# in the series, written (and the contacts logged) every 10 steps, and CONTACTS (a 'contacts'
# dictionary, or nothing)
case_with() {
    local c="$1" contacts="$2"
    e2e_rigid_case "$c" 6
    e2e_replace "$c/system/controlDict" "deltaT          0.05;" "deltaT          0.005;" \
        "writeControl    runTime;" "writeControl    timeStep;" \
        "writeInterval   10;" "writeInterval   10;"
    e2e_crossing_fibres "$c/system/fiberCloud" "$contacts" "$d" 6
    e2e_prepare "$c" "$(basename "$c")"
}

# offset DIR: the fibres' final offset in y over d, and the x of the upper one past the lower
offset() {
    python3 - "$1/postProcessing/fibers/0" "$d" <<'PY'
import sys
folder, d = sys.argv[1], float(sys.argv[2])
def last(name):
    cols, row = None, None
    for line in open(f"{folder}/{name}.dat"):
        if line.startswith("# Time"):
            cols = line[1:].split()
        elif not line.startswith("#") and line.strip():
            row = line.split()
    return {c: float(row[cols.index(c)]) for c in ("centre_x", "centre_y")}
a, b = last("fiber0"), last("fiber1")
print(f"{(a['centre_y'] - b['centre_y']) / d:.6f} {(a['centre_x'] - b['centre_x']) / d:.3f}")
PY
}

on="$box/contacts"
case_with "$on" "contacts { model constraint; tolerance 1e-5; }"
(cd "$on" && "$E2E_TRACKER" > log.uncoupledFiberFoam 2>&1) \
    || { tail -n 20 "$on/log.uncoupledFiberFoam"; e2e_fail "uncoupledFiberFoam with contacts failed"; }
log="$on/log.uncoupledFiberFoam"
grep -q "contacts looked for in a periodic box of (0.01 0.03 0.01) m" "$log" \
    || { grep "contacts" "$log" | head -n 5; e2e_fail "the log does not give the contacts' periodic box"; }
grep -q "at the start 0 segment pairs touch and 0 overlap" "$log" \
    || e2e_fail "the log does not count the pairs touching at the start"
grep -q "walls do not take part in the contact solve" "$log" \
    || e2e_fail "the log does not warn that the walls (rebound in y) are left out of the contact solve"
read -r dy dx <<< "$(offset "$on")"
echo "with contacts: final offset $dy d in y, upper fibre $dx d past the lower"
python3 -c "import sys; dy, dx = $dy, $dx; sys.exit(0 if abs(dy - 1) < 0.01 and dx > 2 else 1)" \
    || e2e_fail "with contacts the fibres ended $dy d apart in y ($dx d in x), expected 1 d within 1 % once passed"
# The series: every step each fibre's touching pairs and smallest gap (columns contacts, minGap)
read -r touching least <<< "$(python3 - "$on/postProcessing/fibers/0" <<'PY'
import sys
folder = sys.argv[1]
touching, least = 0, float("inf")
for name in ("fiber0", "fiber1"):
    cols = None
    for line in open(f"{folder}/{name}.dat"):
        if line.startswith("# Time"):
            cols = line[1:].split()
        elif not line.startswith("#") and line.strip():
            row = line.split()
            touching += int(row[cols.index("contacts")]) > 0
            least = min(least, float(row[cols.index("minGap")]))
print(touching, least)
PY
)" || e2e_fail "the series have no contacts and minGap columns"
echo "series: $touching fibre-steps touching, smallest gap $least m"
python3 -c "import sys; sys.exit(0 if $touching > 10 and $least > -1e-3 * $d else 1)" \
    || e2e_fail "$touching fibre-steps touching (expected the contact's), smallest gap $least m (at least -1e-3 d)"

off="$box/none"
case_with "$off" ""
(cd "$off" && "$E2E_TRACKER" > log.uncoupledFiberFoam 2>&1) \
    || { tail -n 20 "$off/log.uncoupledFiberFoam"; e2e_fail "uncoupledFiberFoam without contacts failed"; }
read -r dy0 dx0 <<< "$(offset "$off")"
echo "without contacts: final offset $dy0 d in y, upper fibre $dx0 d past the lower"
python3 -c "import sys; sys.exit(0 if abs($dy0 - 0.5) < 1e-3 and $dx0 > 2 else 1)" \
    || e2e_fail "without contacts the fibres ended $dy0 d apart, expected their initial 0.5 d"

# refused DIR CONTACTS PATTERN: the run stops and its log says PATTERN
refused() {
    local c="$1" contacts="$2" pattern="$3"
    case_with "$c" "$contacts"
    set +e
    (cd "$c" && "$E2E_TRACKER" > log.run 2>&1)
    local rc=$?
    set -e
    [ "$rc" -ne 0 ] || e2e_fail "$(basename "$c"): the run did not stop"
    grep -q "$pattern" "$c/log.run" \
        || { tail -n 15 "$c/log.run"; e2e_fail "$(basename "$c"): the log does not say '$pattern'"; }
    echo "$(basename "$c"): refused ($(grep -m1 "$pattern" "$c/log.run" | cut -c1-110))"
}
refused "$box/friction" "contacts { staticFriction 0.2; kineticFriction 0.3; }" \
    "Entry 'kineticFriction' = 0.3"
refused "$box/misspelt" "contacts { model constraint; staticFricton 0.4; }" "staticFricton"
refused "$box/repulsive" "contacts { model repulsive; }" "shearRate"
e2e_pass "two fibres crossing in shear leave $dy d apart (1 within 1 %), pass through without contacts ($dy0 d); three bad set-ups refused"
