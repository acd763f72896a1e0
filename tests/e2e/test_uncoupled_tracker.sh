#!/usr/bin/env bash
# End-to-end test: uncoupledFiberFoam, the frozen-flow tracker, against the
# function object under pisoFoam with `flow frozen;`, in the exact steady shear of
# shearBox/rigid (40 s, 800 steps, through the fibre's flip at 37 s), both from
# the same initial U (prepareShearBox's 0/U, byte-identical in the two cases).
# - The tracker's case says ddt steadyState in system/fvSchemes, as a case copied
#   from simpleFoam does, and has no flow entry (live by default): under the
#   tracker its time is physical time all the same (no fiberDeltaT asked for) and
#   the flow frozen (the log says so; the flow structures are built once).
# - Its outputs are pisoFoam's: the time series (a row every step: the same Time
#   and fiberTime, the end-to-end vector to 1e-10 L), the cloud in the same time
#   folders (0, 10, 20, 30, 40) with the same files (ids equal, segment centres to
#   1e-10 L, segment frames to 1e-10), the VTK polylines at the same times (1e-10
#   L); and then byte for byte, with the restart records: both freeze the start
#   time's U (flow frozen copies it before pisoFoam's first step, which changes U
#   at round-off) and run the same code on it.
# - The tracker leaves U alone: U of its last time folder equals 0/U to the 12
#   digits written (relative 1e-11, value by value).
# - Decomposed on 2 ranks (the tutorial's split at x = 0, across the fibre, which
#   is handed to the other processor during the run): the series and the
#   polylines equal the serial tracker's to 1e-10 L, and each processor's U of
#   the last time folder its 0/U.
# - A case without a fiberCloud function object, one whose library cannot be
#   loaded (OpenFOAM only warns) and one with a fiberDeltaT other than deltaT
#   stop the tracker with a message that names the cause.
. "$(dirname "$0")/common.sh"
e2e_init uncoupled_tracker
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar mpirun python3
e2e_tracker
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
L=1.4e-3
tolerance=1e-10

# pisoFoam with the flow frozen
piso="$box/pisoFoam"
e2e_rigid_case "$piso" 40
e2e_add_entry "$piso/system/fiberCloud" "flow            frozen;"
e2e_prepare "$piso" pisoFoam
# The tracker, in a case whose schemes are a steady solver's
trk="$box/tracker"
e2e_rigid_case "$trk" 40
e2e_replace "$trk/system/fvSchemes" "default         Euler;" "default         steadyState;"
e2e_prepare "$trk" tracker
cmp -s "$piso/0/U" "$trk/0/U" || e2e_fail "the two cases do not start from the same 0/U"
par="$box/parallel"
cp -r "$trk" "$par"

t0=$SECONDS
(cd "$piso" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$piso/log.pisoFoam"; e2e_fail "pisoFoam failed"; }
tPiso=$((SECONDS - t0))
t0=$SECONDS
(cd "$trk" && "$E2E_TRACKER" > log.uncoupledFiberFoam 2>&1) \
    || { tail -n 20 "$trk/log.uncoupledFiberFoam"; e2e_fail "uncoupledFiberFoam failed"; }
tTracker=$((SECONDS - t0))
log="$trk/log.uncoupledFiberFoam"
(cd "$trk" && checkFiberCloudRan log.uncoupledFiberFoam) || e2e_fail "the function object did not run under the tracker"
grep -q "^    flow frozen (uncoupledFiberFoam reads U once and never solves it)" "$log" \
    || e2e_fail "the tracker's log does not say the flow is frozen"
grep -q "^    uncoupledFiberFoam: the run's time is the fibres' physical time" "$log" \
    || e2e_fail "the tracker's log does not say its time is physical time"
steps="$(grep -c '^Time = ' "$log")"
[ "$steps" = 800 ] || e2e_fail "the tracker took $steps time steps, expected 800"
builds="$(sed -n 's/.* in \([0-9][0-9]*\) mesh-wide and \([0-9][0-9]*\) local builds.*/\1 \2/p' "$log" \
    | tail -n 1 | awk '{ print $1 + $2 }')"
[ "$builds" = 1 ] || e2e_fail "the tracker built its flow structures ${builds:-no} times, expected once"

# The time series: the same rows (Time and fiberTime), the end-to-end vector
python3 - "$piso/postProcessing/fibers/0/fiber0.dat" "$trk/postProcessing/fibers/0/fiber0.dat" <<'PY' \
    || e2e_fail "the times of the series differ"
import sys
rows = [[[float(x) for x in l.split()[:2]] for l in open(p) if l.strip() and not l.startswith("#")]
        for p in sys.argv[1:]]
if len(rows[0]) != len(rows[1]):
    sys.exit(f"rows: {len(rows[0])} against {len(rows[1])}")
for a, b in zip(*rows):
    if abs(a[0] - b[0]) > 1e-9 or abs(a[1] - b[1]) > 1e-12 * max(1.0, a[1]) or abs(a[0] - a[1]) > 1e-9:
        sys.exit(f"Time, fiberTime: pisoFoam {a}, tracker {b} (fiberTime must be the Time)")
PY
result="$(python3 "$E2E_ROOT/tests/e2e/compare_series.py" "$box" pisoFoam tracker 2>&1)" \
    || e2e_fail "comparing the series: $result"
read -r err turn rows <<< "$result"
python3 -c "import sys; sys.exit(0 if $err <= $tolerance and $turn > 0.5 else 1)" \
    || e2e_fail "tracker vs pisoFoam: max |e_tracker - e_pisoFoam| / L = $err (tolerance $tolerance), largest |e_y|/L $turn (must exceed 0.5: the fibre flipped)"
# The cloud in every written time folder
result="$(python3 "$E2E_ROOT/tests/e2e/compare_clouds.py" "$piso" "$trk" "$L" --min-times 5 2>&1)" \
    || e2e_fail "comparing the clouds: $result"
read -r cloudErr frameErr cloudTimes particles <<< "$result"
python3 -c "import sys; sys.exit(0 if $cloudErr <= $tolerance and $frameErr <= $tolerance else 1)" \
    || e2e_fail "tracker vs pisoFoam clouds: centres $cloudErr L, frames $frameErr (tolerance $tolerance)"
# The VTK polylines
result="$(python3 "$E2E_ROOT/tests/e2e/compare_polylines.py" "$piso/VTK/fibers/fibers.vtp.series" \
    "$trk/VTK/fibers/fibers.vtp.series" "$L" --min-files 5 2>&1)" || e2e_fail "comparing the polylines: $result"
read -r vtkErr vtkTimes _ <<< "$result"
python3 -c "import sys; sys.exit(0 if $vtkErr <= $tolerance else 1)" \
    || e2e_fail "tracker vs pisoFoam polylines: $vtkErr L (tolerance $tolerance)"

# Byte for byte: the series, the polylines, every written cloud and its restart
# record
identical=0
for f in postProcessing/fibers VTK/fibers 0/lagrangian/fibers 0/uniform/lagrangian/fibers \
         {10,20,30,40}/lagrangian/fibers {10,20,30,40}/uniform/lagrangian/fibers; do
    [ -e "$piso/$f" ] || e2e_fail "pisoFoam wrote no $f"
    diff -r "$piso/$f" "$trk/$f" > /dev/null || e2e_fail "$f differs between pisoFoam and the tracker (diff -r)"
    identical=$((identical + $(find "$piso/$f" -type f | wc -l)))
done

# U as it was: the last time folder's against the start's (and none solved);
# same_u START LAST: both hold at least 3 values of 500 cells (a processor's half)
same_u() {
    python3 - "$1" "$2" <<'PY'
import re, sys
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
def values(path):
    text = open(path).read()
    return [float(x) for x in NUMBER.findall(re.sub(r"//.*", "", text[text.index("internalField"):]))]
a, b = values(sys.argv[1]), values(sys.argv[2])
if len(a) != len(b) or len(a) < 1500:
    sys.exit(f"{len(a)} against {len(b)} numbers")
bad = [(x, y) for x, y in zip(a, b) if abs(x - y) > 1e-11 * abs(x)]
if bad:
    sys.exit(f"{len(bad)} values differ, e.g. {bad[0]}")
PY
}
[ -f "$trk/40/U" ] || e2e_fail "the tracker wrote no U into 40/"
same_u "$trk/0/U" "$trk/40/U" || e2e_fail "U of 40/ is not the start's 0/U"
grep -q "Solving for\|^PISO\|^DILUPBiCG\|^DIC" "$log" && e2e_fail "the tracker's log shows a flow solve"

# Decomposed on 2 ranks
(cd "$par" && decomposePar > log.decomposePar 2>&1) \
    || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 "$E2E_TRACKER" -parallel > log.uncoupledFiberFoam 2>&1) \
    || { tail -n 20 "$par/log.uncoupledFiberFoam"; e2e_fail "mpirun -np 2 uncoupledFiberFoam -parallel failed"; }
handed="$(sed -n 's/.*fibres handed to another processor \([0-9][0-9]*\).*/\1/p' "$par/log.uncoupledFiberFoam" | tail -n 1)"
[ "${handed:-0}" -gt 0 ] \
    || e2e_fail "the fibre was never handed to the other processor (count '${handed:-none}'): the decomposed run does not cover a change of owner"
result="$(python3 "$E2E_ROOT/tests/e2e/compare_fibres.py" "$trk" "$par" --tolerance "$tolerance" --min-rows 800 2>&1)" \
    || e2e_fail "comparing the decomposed series: $result"
read -r parErr parOff _ <<< "$result"
[ "$parOff" = 0 ] || e2e_fail "2 ranks vs serial tracker: max |e_par - e_ser| / L = $parErr (tolerance $tolerance)"
result="$(python3 "$E2E_ROOT/tests/e2e/compare_polylines.py" "$trk/VTK/fibers/fibers.vtp.series" \
    "$par/VTK/fibers/fibers.vtp.series" "$L" --min-files 5 2>&1)" || e2e_fail "comparing the decomposed polylines: $result"
read -r parVtk _ <<< "$result"
python3 -c "import sys; sys.exit(0 if $parVtk <= $tolerance else 1)" \
    || e2e_fail "2 ranks vs serial tracker polylines: $parVtk L (tolerance $tolerance)"
for p in 0 1; do
    same_u "$par/processor$p/0/U" "$par/processor$p/40/U" || e2e_fail "processor$p: U of 40/ is not its 0/U"
done

# What stops it
refused() { # NAME MESSAGE: the copy of the tracker's case in $box/NAME, run
    local dir="$box/$1"
    set +e
    (cd "$dir" && "$E2E_TRACKER" > log.uncoupledFiberFoam 2>&1)
    local rc=$?
    set -e
    [ "$rc" -ne 0 ] || e2e_fail "$1: the tracker ran (exit code 0)"
    grep -qF "$2" "$dir/log.uncoupledFiberFoam" || { tail -n 20 "$dir/log.uncoupledFiberFoam"; e2e_fail "$1: no '$2' in the log"; }
}
for c in none missing deltaT; do
    mkdir -p "$box/$c"
    cp -r "$par/0" "$par/constant" "$par/system" "$box/$c/"
done
e2e_replace "$box/none/system/controlDict" '#include "fiberCloud"' ''
refused none "No fiberCloud function object"
e2e_replace "$box/missing/system/fiberCloud" "libs            (fiberFoam);" "libs            (fiberFoamMissing);"
refused missing "The fiberCloud function object fibers did not start"
e2e_add_entry "$box/deltaT/system/fiberCloud" "fiberDeltaT     0.01;"
refused deltaT "Entry 'fiberDeltaT 0.01'"

e2e_pass "tracker vs pisoFoam (flow frozen), 800 steps through the flip: series $err L, clouds at $cloudTimes times $cloudErr L (frames $frameErr), polylines at $vtkTimes times $vtkErr L (tolerance $tolerance), $identical output files byte-identical; U unchanged; 2 ranks vs serial: series $parErr L, polylines $parVtk L (fibre handed over $handed time(s)); pisoFoam $tPiso s, tracker $tTracker s; refused: no fiberCloud, library not loaded, fiberDeltaT != deltaT"
