#!/usr/bin/env bash
# End-to-end test: the time averages of the fibre fields (fieldAverage { timeStart ...; },
# written as fiber<Field>Mean) in the periodic shear box, pisoFoam, dt = 0.05 s
# (check_fields_average.py; every comparison to 1e-10 of the field's largest value):
# - still: 40 fibres along z (the vorticity axis: they neither turn nor bend) at the cell
#   centres of four x rows, in the frozen simple shear: each row translates in x at its
#   own speed, all its fibres crossing into the next cells at once, so every instantaneous
#   field is the same at every step while the segments move from cell to cell. Decomposed
#   onto 3 random-block subdomains (manual), so that they also move from processor to
#   processor, and reconstructed: at t = 0.5 and 1 each Mean equals the instantaneous
#   field (the length weight the segment length per volume) and the number density Mean
#   integrates to 40;
# - series: the tutorial's 200 random fibres, written at every step, averaged from
#   t = 0.3: at t = 0.5 and 1 each Mean equals the average of the fields written at the
#   steps from 0.3 (orientation and velocity weighted by the segment length in the cell
#   at each step), and the state's steps and time are those steps';
# - restart: the series case restarted from its t = 0.5 folder (serial), and the same
#   case decomposed onto 3 manual subdomains, run to 0.5 and restarted from its
#   decomposed 0.5 to 1 and reconstructed: both Means at t = 1 equal the uninterrupted
#   run's;
# - restartOnRestart yes: the restart starts afresh (the log says so) and its Means at
#   t = 1 are the average of the steps from 0.55; restart no (fibres placed from the
#   dictionary): the log says the averages start afresh; a restart asking for other fields,
#   or one whose 0.5 lacks a Mean field, warns naming it and starts afresh.
. "$(dirname "$0")/common.sh"
e2e_init fields_average
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
check="$E2E_ROOT/tests/e2e/check_fields_average.py"
all_fields="fields          (numberDensity volumeFraction orientation velocity);"

run_piso() { # DIR WHAT: pisoFoam in DIR (log.pisoFoam), or fail
    (cd "$1" && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$1/log.pisoFoam"; e2e_fail "$2: pisoFoam failed"; }
}
run_mpi() { # DIR WHAT: pisoFoam on 3 processors in DIR (log.pisoFoam.N)
    local n=$(( $(ls "$1"/log.pisoFoam* 2>/dev/null | wc -l) + 1 ))
    (cd "$1" && mpirun --allow-run-as-root --oversubscribe -np 3 pisoFoam -parallel > "log.pisoFoam.$n" 2>&1) \
        || { tail -n 20 "$1/log.pisoFoam.$n"; e2e_fail "$2: the decomposed pisoFoam failed"; }
}
checked() { # WHAT ARGS...: check_fields_average.py ARGS, its figures appended to results
    local what="$1" r
    shift
    r="$(python3 "$check" "$@" 2>&1)" || e2e_fail "$what: $r"
    results+=("$what: $r")
}
results=()

# --- still: fibres along z in four rows, each row moving as one ---------------------------
still="$box/still"
cp -r "$box/periodic" "$still"
fibres="$(python3 - <<'PY'
rows = [-3.5e-3, -1.5e-3, 0.5e-3, 2.5e-3]
print("fibers {")
for j, y in enumerate(rows):
    for i in range(10):
        x = -4.5e-3 + 1e-3 * i
        print(f"    f{j}_{i} {{ centre ({x:.4e} {y:.4e} 0); direction (0 0 1); }}")
print("}")
PY
)"
# In place of the tutorial's 'generate', its last entry
python3 - "$still/system/fiberCloud" "$fibres" <<'PY' || e2e_fail "still: cannot replace the fibres"
import sys
path, text = sys.argv[1], sys.argv[2]
t = open(path).read()
i = t.index("    generate\n")
open(path, "w").write(t[:i] + "    " + text.strip() + "\n}\n")
PY
e2e_add_entry "$still/system/fiberCloud" "$all_fields"
e2e_add_entry "$still/system/fiberCloud" "fieldAverage    { timeStart 0.25; }"
e2e_add_entry "$still/system/fiberCloud" "flow            frozen;"
e2e_add_entry "$still/system/fiberCloud" "writeVTK        no;"
printf 'endTime 1;\nwriteInterval 0.5;\n' > "$still/system/testMode"
e2e_prepare "$still" still
e2e_manual_decomposition "$still" 3 11 2 3 2
(cd "$still" && decomposePar > log.decomposePar 2>&1) || e2e_fail "still: decomposePar failed"
run_mpi "$still" still
(cd "$still" && reconstructPar > log.reconstructPar 2>&1) || e2e_fail "still: reconstructPar failed"
grep -q "fibres handed to another processor [1-9]" "$still/log.pisoFoam.1" \
    || e2e_fail "still: no fibre moved to another processor (the test needs them to)"
for t in 0.5 1; do
    checked "still t = $t" "$still" "$t" --constant --nfibres 40
done

# --- series: written at every step, averaged from 0.3 ------------------------------------
series="$box/series"
cp -r "$box/periodic" "$series"
e2e_add_entry "$series/system/fiberCloud" "$all_fields"
e2e_add_entry "$series/system/fiberCloud" "fieldAverage    { timeStart 0.3; }"
e2e_add_entry "$series/system/fiberCloud" "writeVTK        no;"
cp -r "$series" "$box/parallel"
printf 'endTime 1;\nwriteInterval 0.05;\n' > "$series/system/testMode"
e2e_prepare "$series" series
run_piso "$series" series
for t in 0.5 1; do
    checked "series t = $t" "$series" "$t" --series 0.3 --nfibres 200
done

# --- restarts ----------------------------------------------------------------------------
restart_of_series() { # DIR: a case restarting from the series case's 0.5, to 1
    mkdir -p "$1"
    cp -r "$series/system" "$series/constant" "$series/0" "$series/0.5" "$1/"
    sed -i "s/^startTime .*/startTime       0.5;/" "$1/system/controlDict"
    printf 'endTime 1;\nwriteInterval 0.25;\n' > "$1/system/testMode"
}
restart="$box/restart"
restart_of_series "$restart"
run_piso "$restart" restart
grep -q "field averages.*: continue those of 0.5: 0.25 s averaged over 5 steps" "$restart/log.pisoFoam" \
    || e2e_fail "restart: the log does not say that the averages of 0.5 are continued"
checked "restart from 0.5" "$series" 1 --reference "$series" --means "$restart"

par="$box/parallel"
printf 'endTime 0.5;\nwriteInterval 0.5;\n' > "$par/system/testMode"
e2e_prepare "$par" parallel
e2e_manual_decomposition "$par" 3 5 3 2 3
(cd "$par" && decomposePar > log.decomposePar 2>&1) || e2e_fail "parallel: decomposePar failed"
run_mpi "$par" parallel
sed -i "s/^startTime .*/startTime       0.5;/" "$par/system/controlDict"
printf 'endTime 1;\nwriteInterval 0.5;\n' > "$par/system/testMode"
run_mpi "$par" "parallel restart"
grep -q "field averages.*: continue those of 0.5" "$par/log.pisoFoam.2" \
    || e2e_fail "parallel restart: the log does not say that the averages of 0.5 are continued"
(cd "$par" && reconstructPar -time 1 > log.reconstructPar 2>&1) || e2e_fail "parallel: reconstructPar failed"
checked "decomposed, restarted, reconstructed" "$series" 1 --reference "$series" --means "$par"

afresh="$box/afresh"
restart_of_series "$afresh"
e2e_replace "$afresh/system/fiberCloud" "fieldAverage    { timeStart 0.3; }" \
    "fieldAverage    { timeStart 0.3; restartOnRestart yes; }"
run_piso "$afresh" "restartOnRestart yes"
grep -q "field averages.*: start afresh (restartOnRestart yes)" "$afresh/log.pisoFoam" \
    || e2e_fail "restartOnRestart yes: the log does not say that the averages start afresh"
checked "restartOnRestart yes" "$series" 1 --series 0.55 --means "$afresh"

placed="$box/placed"
restart_of_series "$placed"
e2e_add_entry "$placed/system/fiberCloud" "restart         no;"
printf 'endTime 0.6;\nwriteInterval 0.1;\n' > "$placed/system/testMode"
run_piso "$placed" "restart no"
grep -q "field averages.*: start afresh: the fibres are placed from the dictionary" "$placed/log.pisoFoam" \
    || e2e_fail "restart no: the log does not say that the averages start afresh"

# Averages that do not match the dictionary: a warning naming the difference, then afresh
other="$box/other"
restart_of_series "$other"
e2e_replace "$other/system/fiberCloud" "fieldAverage    { timeStart 0.3; }" \
    "fieldAverage    { fields (orientation); timeStart 0.3; }"
printf 'endTime 0.6;\nwriteInterval 0.1;\n' > "$other/system/testMode"
run_piso "$other" "other fields"
grep -q "its field averages cannot be continued: .*holds the averages of .*; the dictionary asks for" \
    "$other/log.pisoFoam" || e2e_fail "other fields: no warning naming the fields averaged"
missing="$box/missing"
restart_of_series "$missing"
rm "$missing/0.5/fiberVelocityMean"
printf 'endTime 0.6;\nwriteInterval 0.1;\n' > "$missing/system/testMode"
run_piso "$missing" "a Mean missing"
grep -q "its field averages cannot be continued: .*but not the field .*fiberVelocityMean" \
    "$missing/log.pisoFoam" || e2e_fail "a Mean missing: no warning naming the missing field"

summary="$(printf '%s; ' "${results[@]}")"
e2e_pass "${summary%; }; the restarts' logs say whether the averages continue"
