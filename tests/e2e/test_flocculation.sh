#!/usr/bin/env bash
# End-to-end test: the tutorial tutorials/flocculation (./Allrun -test in a copy): 200 fibres
# at the crowding number N = 60 in a sheared Lees-Edwards box, contacts frictionless and with
# friction, 4 strain units each by the standalone runner. Its floc measure checks what must
# hold whatever the physics: every measure finite, the touching pairs it finds from the
# polylines equal to the runner's count (contacts.csv) at every write, and no gap below
# -1e-3 d. The runner: $FIBERFOAM_CLI, else this checkout's `cargo run --release`.
. "$(dirname "$0")/common.sh"
e2e_init flocculation
e2e_need python3 cargo
mkdir -p "$E2E_TMP/tutorials/shearBox"
cp "$E2E_ROOT/tutorials/shearBox/shearBoxFunctions" "$E2E_TMP/tutorials/shearBox/"
(cd "$E2E_ROOT/tutorials" && tar cf - --exclude=run --exclude=output --exclude='log.*' flocculation) \
    | (cd "$E2E_TMP/tutorials" && tar xf -)
case="$E2E_TMP/tutorials/flocculation"
(cd "$case" && ./Allclean && ./Allrun -test) > "$E2E_TMP/log.Allrun" 2>&1 \
    || { tail -n 20 "$E2E_TMP/log.Allrun"; e2e_fail "the tutorial's Allrun -test failed"; }
grep -q "^PASS" "$case/log.flocMeasure" || e2e_fail "no PASS in the floc measure's log"
tail -n 4 "$case/validation/output/flocs.txt"
e2e_pass "both runs finish, the floc measure is finite, its touching pairs are the runner's, no gap below -1e-3 d"
