#!/usr/bin/env bash
# End-to-end test: the fibre stress (docs/fibre-stress.md). The periodic shear box
# (pisoFoam, one-way) with 12 of its straight rigid fibres (L = 1.4 mm, d = 7.8 um,
# slender-body hydrodynamics) in random directions (generate, seed 5), a row of the
# time series every step, fields (stress) and fieldAverage { fields (stress); }, five
# steps of 1e-4 s (one sub-step each), written at each:
# - every row's S_xx ... S_zz is the model's analytic stresslet of a rigid fibre
#   turning with the flow, zeta_par L^3/12 (p.E p) p p, at the direction the step's
#   sub-step started from (the previous row's), within 1e-4 of zeta_par L^3 gamma/24
#   (check_stresslet.py);
# - at every write time the sum over the cells of fiberStress times the cell volume
#   is the sum of the fibres' stresslets, to 1e-10 relative;
# - decomposed onto 2 processors (simple split in x; at least one fibre has
#   segments on both, checked) and
#   reconstructed, the series' stresslets and fiberStress equal the serial run's to
#   1e-9; fiberStressMean is written, and is the time mean of fiberStress.
. "$(dirname "$0")/common.sh"
e2e_init stresslet
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"
nfibres=12

for c in serial parallel; do
    dir="$box/$c"
    cp -r "$box/periodic" "$dir"
    e2e_replace "$dir/system/fiberCloud" "number          200;" "number          $nfibres;" \
        "seed            7;" "seed            5;"
    e2e_add_entry "$dir/system/fiberCloud" "fields          (stress);"
    e2e_add_entry "$dir/system/fiberCloud" "fieldAverage    { fields (stress); }"
    e2e_add_entry "$dir/system/fiberCloud" "seriesInterval  1;"
    e2e_add_entry "$dir/system/fiberCloud" "writeVTK        no;"
    printf 'endTime 0.0005;\nwriteInterval 0.0001;\ndeltaT 0.0001;\n' > "$dir/system/testMode"
    e2e_prepare "$dir" "$c"
done
ser="$box/serial"
par="$box/parallel"
(cd "$ser" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$ser/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
(cd "$ser" && checkFiberCloudRan log.pisoFoam) || e2e_fail "the fibres did not run"
(cd "$par" && decomposePar > log.decomposePar 2>&1 \
    && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1 \
    && reconstructPar > log.reconstructPar 2>&1) \
    || { tail -n 20 "$par"/log.*; e2e_fail "the decomposed run failed"; }

# Fibres across the split: segments of one fibre on both processors (x < 0 and
# x > 0 of their centres' periodic images, the cloud at the last time)
across="$(E2E_DIR="$E2E_ROOT/tests/e2e" python3 - "$ser" <<'PY' 2>&1
import os, pathlib, sys
sys.path.insert(0, os.environ["E2E_DIR"])
from check_fields import read_list
d = pathlib.Path(sys.argv[1], "0.0005", "lagrangian", "fibers")
# The periodic image in the box [-0.005, 0.005) (the cyclic patches xMin/xMax
# between the two processors too)
x = [(c[0] + 0.005) % 0.01 - 0.005 for c in read_list(d / "unwrappedCentre", 3)]
ids = [int(i) for i in read_list(d / "fiberId", 1)]
sides = {}
for i, xi in zip(ids, x):
    sides.setdefault(i, set()).add(xi > 0)
print(sum(1 for s in sides.values() if len(s) == 2))
PY
)" || e2e_fail "reading the cloud: $across"
[ "$across" -ge 1 ] 2>/dev/null || e2e_fail "no fibre across the processors' split ($across): draw others"

results=("$across fibres across the split")
r="$(python3 "$E2E_ROOT/tests/e2e/check_stresslet.py" "$ser" "$nfibres" 2>&1)" \
    || e2e_fail "serial: $r"
echo "$r"
results+=("serial: ${r//$'\n'/; }")
r="$(python3 "$E2E_ROOT/tests/e2e/check_stresslet.py" "$par" "$nfibres" --reference "$ser" 2>&1)" \
    || e2e_fail "decomposed on 2, reconstructed: $r"
echo "$r"
results+=("decomposed: ${r//$'\n'/; }")

# The time mean: fiberStressMean at the last write time is the mean of the five
# steps' fiberStress (equal steps), to 1e-9 of its largest value.
r="$(E2E_DIR="$E2E_ROOT/tests/e2e" python3 - "$ser" <<'PY' 2>&1
import os, pathlib, sys
sys.path.insert(0, os.environ["E2E_DIR"])
from check_fields import read_list
case = pathlib.Path(sys.argv[1])
times = ["0.0001", "0.0002", "0.0003", "0.0004", "0.0005"]
fields = [read_list(case / t / "fiberStress", 6) for t in times]
mean = read_list(case / times[-1] / "fiberStressMean", 6)
big = max(abs(x) for f in fields for v in f for x in v)
err = max(abs(m[c] - sum(f[i][c] for f in fields) / len(fields))
          for i, m in enumerate(mean) for c in range(6)) / big
if err > 1e-9:
    sys.exit(f"fiberStressMean differs from the mean of fiberStress by {err:.2e} (> 1e-9)")
print(f"fiberStressMean = mean of the 5 steps' fiberStress within {err:.2e}")
PY
)" || e2e_fail "$r"
echo "$r"
results+=("$r")
e2e_pass "${results[*]}"
