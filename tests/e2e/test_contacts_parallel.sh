#!/usr/bin/env bash
# End-to-end test: contacts between fibres in a decomposed run. uncoupledFiberFoam in the
# exact steady shear of shearBox/rigid (gamma 4.69/s; cyclic in x and z, walls at y = +-5 mm),
# split at x = 0 into 2 processors by the tutorial's decomposeParDict (method simple). 64
# straight fibres (L 1 mm, d 50 um, 4 segments) at random about the split (crowding number
# about 10; most of them cross x = 0), contacts by the constraint model (tolerance 1e-5 d),
# deltaT 5 ms to t = 2 s (400 steps, 9.4 strain units), written every 20 steps (binary).
# - Frictionless, 2 ranks equal the serial run to 1e-10 L: every fibre's centre and
#   end-to-end vector at every step of the series; the touching pairs the log counts at every
#   write time are the same; and there were contacts (contact points with force at the write
#   times, fibres cut by the split at the start).
# - With friction (mu_s 0.4, mu_k 0.3) the same fibres: 2 ranks follow serial to round-off
#   until the contact solve (a stick or slip, the iteration's stopping pass) carries the
#   round-off of the sampled flow (the processors interpolate at 1e-16 apart) far above it.
#   The control: the serial run again with the fibres moved by 1e-13 L at the start ends as far
#   from it. The test holds 2 ranks within 4e-3 d (2e-4 L), the contact solve's tolerance over
#   the run's 400 steps: a contact missed across the split moves fibres by about a diameter.
# - Two fibres crossing with friction (mu_s = mu_k = 0.3) while the upper one's middle crosses
#   x = 0: their cluster changes processors in contact, with the remembered contact points
#   (counted); within 2e-4 L of serial, the control printed beside.
# - Restarts of the decomposed cases at t = 1 s (the contact memory read back on 2 ranks,
#   the fibres taken to their clusters' processors in the first step): equal to the
#   uninterrupted decomposed run to 1e-10 L, frictionless and with friction.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/contacts_case.sh"
e2e_init contacts_parallel
e2e_need blockMesh postProcess decomposePar mpirun python3
e2e_tracker
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)

# pair NAME CONTACTS [crossing]: the case run serial (NAME/serial) and on 2 ranks
# (NAME/parallel); its fibres the 64 at random, or with crossing the two of test_contacts.sh
# 3 d apart about x = 0.32 d (the upper one crosses x = 0 while pressed on the lower)
pair() {
    local name="$1" contacts="$2" fibres="${3:-random}" mode c
    for mode in serial parallel; do
        c="$box/$name/$mode"
        mkdir -p "$box/$name"
        e2e_rigid_case "$c" 2
        e2e_replace "$c/system/controlDict" "deltaT          0.05;" "deltaT          0.005;" \
            "writeControl    runTime;" "writeControl    timeStep;" \
            "writeInterval   10;" "writeInterval   20;"
        if [ "$fibres" = crossing ]; then
            e2e_crossing_fibres "$c/system/fiberCloud" "$contacts" 5e-5 3 1.6e-5
        else
            e2e_random_fibres "$c/system/fiberCloud" "$contacts" 64 7 1.2e-3 5e-4 1.2e-3
        fi
        e2e_prepare "$c" "$name/$mode"
        # Binary clouds: a restart starts from the exact state (edited as text: foamDictionary
        # -set would write the included fibres at 6 digits)
        e2e_replace "$c/system/controlDict" "writeFormat     ascii;" "writeFormat     binary;"
    done
    (cd "$box/$name/serial" && "$E2E_TRACKER" > log.run 2>&1) \
        || { tail -n 20 "$box/$name/serial/log.run"; e2e_fail "$name: the serial run failed"; }
    c="$box/$name/parallel"
    (cd "$c" && decomposePar > log.decomposePar 2>&1) \
        || { tail -n 20 "$c/log.decomposePar"; e2e_fail "$name: decomposePar failed"; }
    (cd "$c" && "${mpi[@]}" "$E2E_TRACKER" -parallel > log.run 2>&1) \
        || { tail -n 20 "$c/log.run"; e2e_fail "$name: the decomposed run failed"; }
    grep -q "each cluster of fibres that may touch in a step is stepped by one processor" "$c/log.run" \
        || e2e_fail "$name: the decomposed run's log does not say how its contacts are solved"
}

# series ROOT A B ROWS: the largest difference of the fibres' centres and end-to-end vectors
# over every row (at least ROWS) of every fibre's series, over L; the rows compared; the fibres
# cut by x = 0 at the start (A's first row); the fibres
series() {
    python3 "$E2E_ROOT/tests/e2e/compare_fibre_series.py" "$1/$2" "$1/$3" --min-rows "$4"
}
# census LOG: the touching pairs at every write time, and the contact points with force summed
census() {
    sed -n 's/.*contacts: \([0-9]*\) segment pairs touch.* \([0-9]*\) contact points with force.*/\1 \2/p' "$1"
}
# compare NAME: the differences of NAME's two runs (err, rows, cut, touching, forced); the
# touching pairs at the write times must be the same
compare() {
    local name="$1" err rows cut fibres
    read -r err rows cut fibres <<< "$(series "$box/$name" serial parallel 400)" || e2e_fail "$name: comparing the series"
    [ "$fibres" = 64 ] || e2e_fail "$name: $fibres fibre series, expected 64"
    diff <(census "$box/$name/serial/log.run" | cut -d' ' -f1) <(census "$box/$name/parallel/log.run" | cut -d' ' -f1) > /dev/null \
        || e2e_fail "$name: the touching pairs at the write times differ: serial $(census "$box/$name/serial/log.run" | cut -d' ' -f1 | tr '\n' ' '), 2 ranks $(census "$box/$name/parallel/log.run" | cut -d' ' -f1 | tr '\n' ' ')"
    echo "$err $rows $cut $(census "$box/$name/parallel/log.run" | awk '{t += $1; f += $2} END {print t + 0, f + 0}')"
}

pair frictionless "contacts { model constraint; tolerance 1e-5; }"
read -r err rows cut touching forced <<< "$(compare frictionless)"
echo "frictionless, 2 ranks against serial: max |x_par - x_ser| / L = $err over $rows rows; $cut fibres cut by the split at the start; at the 20 write times $touching touching pairs, $forced contact points with force (summed)"
python3 -c "import sys; sys.exit(0 if $err <= 1e-10 and $cut >= 5 and $forced >= 100 else 1)" \
    || e2e_fail "frictionless, 2 ranks against serial: $err L (tolerance 1e-10), $cut fibres cut by the split (at least 5), $forced contact points with force at the write times (at least 100)"

clusters="$(grep "clusters of fibres that may touch" "$box/frictionless/parallel/log.run" | tail -n 1)"
[ -n "$clusters" ] || e2e_fail "the decomposed run's log does not give its clusters at the write times"
echo "last write time: ${clusters#*: }"

pair friction "contacts { model constraint; staticFriction 0.4; kineticFriction 0.3; tolerance 1e-5; }"
# Fibres changed processors (clusters forming and breaking up), with what the contacts
# remembered of them
handed="$(sed -n 's/.*fibres handed to another processor \([0-9][0-9]*\).*/\1/p' "$box/friction/parallel/log.run" | tail -n 1)"
carried="$(sed -n 's/.*to another processor since the last write time \([0-9][0-9]*\).*/\1/p' "$box/friction/parallel/log.run" | awk '{s += $1} END {print s + 0}')"
echo "friction, 2 ranks: fibres handed to the other processor ${handed:-0} times, remembered contact points carried with them $carried"
[ "${handed:-0}" -gt 0 ] || e2e_fail "no fibre changed processors: the test does not cover clusters moving"
read -r ferr frows fcut ftouching fforced <<< "$(compare friction)"
echo "friction, 2 ranks against serial: max |x_par - x_ser| / L = $ferr over $frows rows; $ftouching touching pairs, $fforced contact points with force at the write times"
python3 -c "import sys; sys.exit(0 if $ferr <= 2e-4 and $fforced >= 100 else 1)" \
    || e2e_fail "friction, 2 ranks against serial: $ferr L (tolerance 2e-4 L: 4e-3 d), $fforced contact points with force (at least 100)"
# nudged NAME: NAME's serial run again with each fibre moved by 1e-16 m (1e-13 L) in y at the
# start, up and down in turn, as round-off moves it (NAME/nudged): the control, how far the
# model itself carries a round-off apart
nudged() {
    local control="$box/$1/nudged"
    cp -r "$box/$1/serial" "$control"
    rm -rf "$control/postProcessing" "$control"/[1-9]* "$control"/0.*
    python3 - "$control/system/fiberCloud" <<'PY' || e2e_fail "$1: cannot nudge the fibres"
import itertools, re, sys
path = sys.argv[1]
t = open(path).read()
sign = itertools.cycle((1e-16, -1e-16))
t = re.sub(r"(\w+ \{ centre \([^ ]+ )([^ ]+) ", lambda m: m.group(1) + repr(float(m.group(2)) + next(sign)) + " ", t)
open(path, "w").write(t)
PY
    (cd "$control" && "$E2E_TRACKER" > log.run 2>&1) \
        || { tail -n 20 "$control/log.run" >&2; e2e_fail "$1: the nudged serial run failed"; }
}
nudged friction
read -r nerr _ <<< "$(series "$box/friction" serial nudged 400)" || e2e_fail "comparing the nudged run"
echo "friction, serial against serial with the fibres moved by 1e-13 L in y at the start: $nerr L"

# The crossing pair with friction (mu_s = mu_k = 0.3): the upper fibre, its cluster's first,
# crosses x = 0 while the two are pressed together, so the cluster goes to the other processor
# with what the contacts remember of it. (With mu_s 0.8 and mu_k 0.2 whether the upper fibre
# sticks is decided by round-off: the serial run nudged by 1e-13 L ends 8.2e-3 L apart.)
pair crossing "contacts { model constraint; staticFriction 0.3; kineticFriction 0.3; tolerance 1e-5; }" crossing
read -r cerr crows _ cfibres <<< "$(series "$box/crossing" serial parallel 400)" || e2e_fail "crossing: comparing the series"
ccarried="$(sed -n 's/.*to another processor since the last write time \([0-9][0-9]*\).*/\1/p' "$box/crossing/parallel/log.run" | awk '{s += $1} END {print s + 0}')"
echo "crossing with friction, 2 ranks against serial: max |x_par - x_ser| / L = $cerr over $crows rows; remembered contact points carried to the other processor $ccarried"
nudged crossing
read -r cnerr _ <<< "$(series "$box/crossing" serial nudged 400)" || e2e_fail "crossing: comparing the nudged run"
echo "crossing with friction, serial against serial nudged by 1e-13 L: $cnerr L"
python3 -c "import sys; sys.exit(0 if $cerr <= 2e-4 and $ccarried > 0 and $cfibres == 2 else 1)" \
    || e2e_fail "crossing with friction: 2 ranks against serial $cerr L (tolerance 2e-4 L), $ccarried remembered contact points carried (more than 0 asked)"

# restarted NAME: NAME's decomposed case restarted at t = 1 s on 2 ranks; prints the largest
# difference from the uninterrupted decomposed run over L, the rows compared, what was restored
restarted() {
    local par="$box/$1/parallel" restart="$box/$1/restart" p worst rows fibres
    mkdir -p "$restart"
    cp -r "$par/constant" "$par/system" "$restart/"
    for p in "$par"/processor*; do
        mkdir -p "$restart/$(basename "$p")"
        cp -r "$p/constant" "$p/1" "$restart/$(basename "$p")/"
    done
    e2e_replace "$restart/system/controlDict" "startTime       0;" "startTime       1;"
    (cd "$restart" && "${mpi[@]}" "$E2E_TRACKER" -parallel > log.run 2>&1) \
        || { tail -n 20 "$restart/log.run" >&2; e2e_fail "$1: the restart of the decomposed case failed"; }
    local restored
    restored="$(grep -m1 -o "restored [0-9]* remembered contact points ([0-9]* sliding)" "$restart/log.run" | cut -d' ' -f2,6 | tr -d '(')"
    local compared
    compared="$(python3 "$E2E_ROOT/tests/e2e/compare_fibre_series.py" "$par" "$restart" --after 1 --min-rows 190)" \
        || { echo "$compared" >&2; return 1; }
    read -r worst rows _ fibres <<< "$compared"
    [ "$fibres" = 64 ] || { echo "$1: $fibres fibre series, expected 64" >&2; return 1; }
    echo "$worst $rows ${restored:-0 0}"
}
read -r rerr rrows remembered _ <<< "$(restarted frictionless)" || e2e_fail "frictionless: comparing the restart"
echo "frictionless, restart at t = 1 s on 2 ranks ($remembered contact points restored): max |x - x_uninterrupted| / L = $rerr over $rrows rows"
python3 -c "import sys; sys.exit(0 if $rerr <= 1e-10 and $remembered > 0 else 1)" \
    || e2e_fail "frictionless: the decomposed restart differs from the uninterrupted run by $rerr L (tolerance 1e-10), $remembered contact points restored"
read -r ferr2 frows2 fremembered fsliding <<< "$(restarted friction)" || e2e_fail "friction: comparing the restart"
echo "friction, restart at t = 1 s on 2 ranks ($fremembered contact points restored, $fsliding sliding): max |x - x_uninterrupted| / L = $ferr2 over $frows2 rows"
python3 -c "import sys; sys.exit(0 if $ferr2 <= 1e-10 and $fremembered > 0 else 1)" \
    || e2e_fail "friction: the decomposed restart differs from the uninterrupted run by $ferr2 L (tolerance 1e-10), $fremembered contact points restored"
e2e_pass "frictionless: 2 ranks equal serial to $err L ($cut fibres across the split, $forced contact points with force at the write times); with friction $ferr L (serial nudged by 1e-13 L: $nerr L); the decomposed restarts equal the uninterrupted runs to $rerr L and $ferr2 L"
