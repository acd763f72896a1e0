#!/usr/bin/env bash
# End-to-end test: fibres injected over time in a channel (tests/e2e/injection_case.sh:
# uniform 0.05 m/s through 20 mm, icoFoam, flow frozen) with one fibre of the
# dictionary and three injectors: at the inlet patch 230 fibres/s from 0.05 s for
# 0.4 s along the flow (1.15 per 5 ms step: the fractions carried over), 10 in the
# cell zone 'middle' from 0.1 s over 0.2 s, 15 in a box from 0.1 s over 0.3 s with
# lengths uniform in [1, 2) mm and Young's moduli normal; to 0.6 s, when about half
# have left through the outlet. Runs: serial, 2 processors (the inlet split between
# them), serial stopped at 0.3 s and restarted to 0.6 s, and the same on 2
# processors. Checks, with their tolerances:
# - the count: at every step and write time each injector's count is the floor of
#   rate x (t - start) (number x (t - start)/duration), so every window's count is
#   the rate's within one fibre (less than 1), and the totals are 92, 10 and 15;
# - the same fibres on 1 and 2 processors and after the restart: injected.dat byte
#   for byte, the same fibres escaped at the same times through the same patch
#   (positions within 1e-12 m), the time series' centres within 1e-12 m;
# - the budget: placed + injected = in the domain + escaped + removed in the
#   end-of-run line of each run ("closes"), each number equal to what the files say
#   (injected.dat, escaped.dat per patch, the fibres of the cloud at 0.6 s).
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/injection_case.sh"
e2e_init injection
e2e_need icoFoam blockMesh topoSet decomposePar mpirun python3
export LD_LIBRARY_PATH="$E2E_ROOT/build${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
check="$E2E_ROOT/tests/e2e/check_injection.py"

injectors='        inlet  { type patch; patch inlet; rate 230; start 0.05; duration 0.4; direction flow; seed 7; }
        middle { type cellZone; cellZone middle; number 10; start 0.1; duration 0.2; seed 3; }
        box    { type box; box ((0.004 0.002 0.001) (0.008 0.008 0.003)); number 15; start 0.1; duration 0.3;
                 lengthDistribution { type uniform; min 1e-3; max 2e-3; }
                 youngsModulusDistribution { type normal; mean 1e8; sigma 1e7; } }'
fibre='fibers { fiber0 { centre (0.01 0.005 0.002); direction (0 1 0); } }'
for c in serial parallel restart restartParallel; do
    e2e_channel_case "$E2E_TMP/$c" 0.6 "$injectors" "$fibre"
done
e2e_run "$E2E_TMP/serial"
e2e_run "$E2E_TMP/parallel" 2
for c in restart restartParallel; do
    np=1; [ "$c" = restartParallel ] && np=2
    sed -i 's/^endTime .*/endTime 0.3;/' "$E2E_TMP/$c/system/controlDict"
    e2e_run "$E2E_TMP/$c" "$np"
    sed -i 's/^endTime .*/endTime 0.6;/' "$E2E_TMP/$c/system/controlDict"
    e2e_run "$E2E_TMP/$c" "$np"
    grep -q "injection continues from 77 fibres injected before (inlet 57 middle 10 box 10)" "$E2E_TMP/$c/log.icoFoam" \
        || e2e_fail "$c: the restart does not continue the injection from 77 fibres"
done

counts="$(python3 "$check" counts "$E2E_TMP/serial" \
    inlet:rate:230:0.05:0.4 middle:number:10:0.1:0.2 box:number:15:0.1:0.3)" \
    || e2e_fail "counts: $counts"
for c in parallel restart restartParallel; do
    same="$(python3 "$check" same "$E2E_TMP/serial" "$E2E_TMP/$c")" || e2e_fail "$c against serial: $same"
done
budgets=""
for c in serial parallel restart restartParallel; do
    b="$(python3 "$check" budget "$E2E_TMP/$c" 0.6 1)" || e2e_fail "$c: budget: $b"
    budgets="$budgets$b"$'\n'
done
[ "$(printf '%s' "$budgets" | sort -u | wc -l)" = 1 ] || e2e_fail "the budgets differ: $budgets"
grep -q "candidates not wholly inside the mesh drawn again" "$E2E_TMP/serial/log.icoFoam" \
    || e2e_fail "no candidate was drawn again (the zone's random directions reach the walls)"
e2e_pass "counts match the rates (rows, largest |count - rate x window|: $counts); serial, 2 processors and both restarts inject and lose the same fibres ($same: injected.dat lines, escaped, series rows, largest difference m); budget $(printf '%s' "$budgets" | head -n 1)"
