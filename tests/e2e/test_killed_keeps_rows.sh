#!/usr/bin/env bash
# End-to-end test: a run killed between write times (SIGKILL: no flush, no destructor) keeps
# the time-series rows of its steps but the last second of wall clock. shearBox/rigid with
# explicit bending and E = 1e13 Pa (a step of about 10^6 sub-steps, seconds of CPU each, as a
# step of a large case would take), the solver's first write time far away: pisoFoam is
# killed after its third step, and fiber0.dat must hold a row for each of those steps (the
# rows are flushed at least once a second, FiberCloudWriter::seriesFlushSeconds; buffered
# until the write times, three rows would still be in memory).
. "$(dirname "$0")/common.sh"
e2e_init killed_keeps_rows
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

dir="$E2E_TMP/shearBox/slowSteps"
e2e_rigid_case "$dir" 10
e2e_replace "$dir/system/fiberCloud" \
    "youngsModulus   2e9;" "youngsModulus   1e13;" \
    "    hydrodynamics   segments;"$'\n' "    hydrodynamics   segments;"$'\n'"    bending         explicit;"$'\n'
e2e_prepare "$dir"

# Start the solver; once the fourth step has begun (its "Time =" line, printed after the
# third step's function objects ran: the fibres' step and its row), kill it.
(cd "$dir" && exec pisoFoam > log.pisoFoam 2>&1) &
pid=$!
deadline=$((SECONDS + 300))
# (Until the solver's shell has made the log, grep prints no count: take that as 0, not as a
# failed comparison that would end the wait before the solver started.)
started() {
    local n
    n="$(grep -c '^Time = ' "$dir/log.pisoFoam" 2>/dev/null || true)"
    echo "${n:-0}"
}
while [ "$(started)" -lt 4 ]; do
    if ! kill -0 "$pid" 2>/dev/null; then
        tail -n 20 "$dir/log.pisoFoam"
        e2e_fail "pisoFoam ended before its fourth step"
    fi
    [ "$SECONDS" -lt "$deadline" ] || { kill -9 "$pid"; e2e_fail "pisoFoam did not reach its fourth step in 300 s"; }
    sleep 0.2
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true

result="$(python3 - "$dir" <<'PY'
import sys, pathlib, re
case = pathlib.Path(sys.argv[1])
log = (case / "log.pisoFoam").read_text()
# CPU time at the end of each step (ClockTime, the wall clock, is in whole seconds; the
# step is CPU-bound, and its wall-clock time is at least its CPU time)
clock = [float(c) for c in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", log)]
substeps = [int(s) for s in re.findall(r"substeps (\d+)", log)]
# The function objects run after the solver's step, before the next "Time =" line: every
# "Time =" line but the first follows a completed fibre step and its row
steps = len(re.findall(r"^Time = ", log, re.M)) - 1
step_wall = min(b - a for a, b in zip(clock, clock[1:])) if steps >= 2 else 0.0
files = sorted(case.glob("postProcessing/fibers/*/fiber0.dat"))
rows = []
if files:
    rows = [float(l.split()[0]) for l in files[0].read_text().splitlines()
            if l.strip() and not l.startswith("#")]
written = [p.name for p in case.iterdir() if re.fullmatch(r"[0-9.eE+-]+", p.name) and float(p.name) > 0]
print(steps, len(rows), f"{step_wall:.2f}", max(substeps) if substeps else 0, len(written))
PY
)" || e2e_fail "cannot read the run: $result"
read -r steps nrows step_wall substeps written <<< "$result"
echo "killed after $steps completed steps (shortest step after the first: $step_wall s CPU, up to $substeps sub-steps); fiber0.dat has $nrows rows; time folders written: $written"
[ "$written" -eq 0 ] || e2e_fail "the solver wrote a time folder before the kill: the test shows nothing"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) > 1.2 else 1)" "$step_wall" \
    || e2e_fail "a step took only $step_wall s of CPU, not well above the 1 s flush interval: the test shows nothing"
[ "$steps" -ge 3 ] || e2e_fail "only $steps steps completed before the kill"
# Every completed step's row is on the disk (a step is longer than the flush interval);
# a row of a step the log had not reported yet may be there too.
[ "$nrows" -ge "$steps" ] \
    || e2e_fail "fiber0.dat has $nrows rows after $steps completed steps of $step_wall s or more each: rows of completed steps were lost with the kill"
[ "$nrows" -le $((steps + 1)) ] || e2e_fail "fiber0.dat has $nrows rows, more than the $steps steps run"
e2e_pass "pisoFoam killed (SIGKILL) after $steps steps of at least $step_wall s each, before any write time: fiber0.dat holds $nrows rows"
