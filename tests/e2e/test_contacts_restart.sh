#!/usr/bin/env bash
# End-to-end test: a restart with contacts and friction equals the uninterrupted run
# (docs/contacts.md, "Restarts"). The shear of shearBox/rigid (gamma 4.69/s), two straight
# fibres along z (L 1 mm, d 50 um, 4 segments) 3 d apart in x, their axes d/2 apart in y,
# crossing as in test_contacts.sh but with friction (mu_s 0.8, mu_k 0.2: a contact that slides
# keeps a bound four times lower than one that sticks), deltaT 5 ms, every 20 steps written
# (ASCII, 17 digits: the states read back bit for bit). Under uncoupledFiberFoam (the exact
# shear, frozen) and under pisoFoam:
# - uninterrupted to T = 2 s; again to T/2 = 1 s (in contact: it lasts from about 0.9 to
#   1.3 s) and restarted from there (startFrom latestTime) to T, the memory restored (the log
#   says how many points): the segments' unwrapped centres at every write time after T/2 equal
#   to 1e-10 L under both (a restored fibre keeps the frames the step left: orthonormalising
#   them again moved a restart by an ulp, which the contact solve under pisoFoam carried to
#   7e-10 L);
# - the same restart with the written contact memory removed: a warning in the log, and a
#   difference (printed) above the tolerance (the test fails if the memory makes none);
# - a malformed memory (not 10 numbers per contact point) stops the run with a message naming
#   the file.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/contacts_case.sh"
e2e_init contacts_restart
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_tracker
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
d=5e-5
L=1e-3
memory="uniform/lagrangian/fibers/contactMemory"

# case DIR END: the two fibres with friction, to END s
case_with() {
    local c="$1"
    e2e_rigid_case "$c" "$2"
    e2e_replace "$c/system/controlDict" "deltaT          0.05;" "deltaT          0.005;" \
        "writeControl    runTime;" "writeControl    timeStep;" \
        "writeInterval   10;" "writeInterval   20;" \
        "writePrecision  12;" "writePrecision  17;"
    e2e_crossing_fibres "$c/system/fiberCloud" \
        "contacts { model constraint; staticFriction 0.8; kineticFriction 0.2; tolerance 1e-5; }" "$d" 3
    e2e_prepare "$c" "$(basename "$c")"
}

# run DIR SOLVER: SOLVER (pisoFoam, or the tracker) in DIR, log in DIR/log.run
run() {
    (cd "$1" && "$2" > log.run 2>&1) || { tail -n 20 "$1/log.run"; e2e_fail "$(basename "$2") in $(basename "$1") failed"; }
}

# restart_from HALF DIR: a copy of HALF's case and its time folders up to 1 s, to run on to 2 s
restart_from() {
    mkdir -p "$2"
    cp -r "$1/constant" "$1/system" "$2/"
    local t
    for t in "$1"/[0-9]*; do
        case "$(basename "$t")" in *[!0-9.]*) continue ;; esac
        python3 -c "import sys; sys.exit(0 if float('$(basename "$t")') <= 1 else 1)" && cp -r "$t" "$2/"
    done
    printf 'endTime 2;\n' > "$2/system/testMode"
    foamDictionary -entry startFrom -set latestTime "$2/system/controlDict" > /dev/null
}

# difference A B: the largest distance of a segment's unwrapped centre between the two cases at
# their common write times after 1 s, over L; and how many times were compared
difference() {
    python3 - "$1" "$2" "$L" <<'PY'
import pathlib, re, sys
a, b, length = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), float(sys.argv[3])
def centres(case, t):
    f = case / t / "lagrangian" / "fibers" / "unwrappedCentre"
    if not f.exists():
        return None
    return [tuple(map(float, m)) for m in re.findall(r"\(([-+\deE.]+) ([-+\deE.]+) ([-+\deE.]+)\)", f.read_text())]
times = sorted({p.name for p in a.iterdir() if re.fullmatch(r"\d+(\.\d+)?", p.name) and float(p.name) > 1})
worst, n = 0.0, 0
for t in times:
    x, y = centres(a, t), centres(b, t)
    if x is None or y is None:
        continue
    if len(x) != len(y) or not x:
        sys.exit(f"at t = {t}: {len(x)} against {len(y)} segments")
    worst = max(worst, max(max(abs(p - q) for p, q in zip(u, v)) for u, v in zip(x, y)))
    n += 1
print(f"{worst / length:.3e} {n}")
PY
}

# check SOLVER TAG TOLERANCE: the runs above under SOLVER in $box/TAG-*; sets err, rows (with
# the memory), err0 (without), remembered and sliding (at 1 s)
check() {
    local solver="$1" tag="$2" tolerance="$3"
    local full="$box/$tag-full" half="$box/$tag-half" restart="$box/$tag-restart" forgot="$box/$tag-forgot"
    case_with "$full" 2
    run "$full" "$solver"
    [ -f "$full/1/$memory" ] || e2e_fail "$tag: no contact memory written at t = 1 ($full/1/$memory)"
    read -r remembered sliding <<< "$(python3 - "$full/1/$memory" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
body = t[t.index("}") + 1:]
m = re.search(r"(\d+)\s*\((.*)\)", body, re.S)
v = [float(x) for x in m.group(2).split()]
assert len(v) == int(m.group(1)) and len(v) % 10 == 0, "not 10 numbers per contact point"
print(len(v) // 10, sum(int(v[10 * i + 9]) for i in range(len(v) // 10)))
PY
)" || e2e_fail "$tag: cannot read the contact memory $full/1/$memory"
    echo "$tag: at t = 1 s $remembered contact points remembered, $sliding sliding"
    [ "$remembered" -gt 0 ] || e2e_fail "$tag: the fibres are not in contact at t = 1 s (nothing remembered)"

    case_with "$half" 1
    run "$half" "$solver"
    [ -f "$half/1/$memory" ] || e2e_fail "$tag: the run to 1 s wrote no contact memory"

    restart_from "$half" "$restart"
    run "$restart" "$solver"
    grep -q "restored $remembered remembered contact points" "$restart/log.run" \
        || { grep "contact" "$restart/log.run" | head -n 5; e2e_fail "$tag: the restart did not restore the $remembered remembered contact points"; }
    read -r err rows <<< "$(difference "$full" "$restart")" || e2e_fail "$tag: comparing the restart"
    echo "$tag: restart with the memory: max |x - x_full| / L = $err over $rows write times"

    restart_from "$half" "$forgot"
    rm "$forgot/1/$memory"
    run "$forgot" "$solver"
    grep -q "restart without .*contactMemory.*: the contacts start afresh" "$forgot/log.run" \
        || e2e_fail "$tag: no warning when the contact memory is missing"
    read -r err0 rows0 <<< "$(difference "$full" "$forgot")" || e2e_fail "$tag: comparing the restart without the memory"
    echo "$tag: restart without the memory: max |x - x_full| / L = $err0 over $rows0 write times"

    python3 -c "import sys; sys.exit(0 if $rows >= 5 and $err <= $tolerance else 1)" \
        || e2e_fail "$tag: restart with the memory vs uninterrupted: max difference / L = $err over $rows write times (tolerance $tolerance)"
    python3 -c "import sys; sys.exit(0 if $err0 > $tolerance else 1)" \
        || e2e_fail "$tag: without the memory the restart differs by only $err0 L: the test does not show the memory matters"
}

check "$E2E_TRACKER" tracker 1e-10
tracker="$err L (without the memory $err0 L)"
points="$remembered points remembered, $sliding sliding"
check pisoFoam piso 1e-10
piso="$err L (without $err0 L)"

bad="$box/malformed"
restart_from "$box/tracker-half" "$bad"
python3 - "$bad/1/$memory" <<'PY'
import sys
p = sys.argv[1]
t = open(p).read()
head = t[:t.index("}") + 1]
open(p, "w").write(head + "\n\n3(1 2 3)\n")
PY
set +e
(cd "$bad" && "$E2E_TRACKER" > log.run 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || e2e_fail "a malformed contact memory did not stop the run"
grep -q "1/$memory\" holds 3 numbers, not 10 per contact point" "$bad/log.run" \
    || { tail -n 15 "$bad/log.run"; e2e_fail "the malformed memory's error does not name the file"; }

e2e_pass "restart at 1 s in contact ($points) follows the uninterrupted run: tracker $tracker (tolerance 1e-10), pisoFoam $piso (tolerance 1e-10); a missing memory warned of, a malformed one refused"
