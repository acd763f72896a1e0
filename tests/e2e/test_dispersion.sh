#!/usr/bin/env bash
# End-to-end test: turbulent dispersion (dispersion stochastic) in homogeneous,
# frozen turbulence without a mean flow. The shear box (periodic in x and z)
# with U = 0 and uniform k = 1e-4 m2/s2, epsilon = 1e-3 m2/s3 read from 0/
# (no turbulence model solves them): eddies of k/epsilon = 0.1 s, 9 steps of
# 0.012 s each, u' = sqrt(2k/3) |g| along a random direction. 200 rigid fibres
# (relaxation time m/zeta ~ 1e-5 s: they follow u') after 20 eddies
# (t = 2.16 s) have spread in x and z with
#   <dx^2> = 20 (2k/9) (9 dt)^2 = 5.184e-6 m2
# (the fluctuation's variance per component sigma^2/3 = 2k/9 held for an eddy
# of 9 steps), checked within 4 standard errors of the mean of 400 squared
# displacements (sqrt(2/400): 28 %). The walls in y rebound the fibres and do
# not enter x or z. 2 processors give the serial run's fibres; dispersion
# gradient with a uniform k (no gradient) moves nothing; without k the run is
# refused naming the fields.
. "$(dirname "$0")/common.sh"
e2e_init dispersion
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"

field() { # FILE CLASS NAME DIMENSIONS VALUE
    cat > "$1" <<EOF2
FoamFile { version 2.0; format ascii; class $2; object $3; }
dimensions $4;
internalField uniform $5;
boundaryField
{
    top { type $6; }
    bottom { type $6; }
    "(xMin|xMax|zMin|zMax)" { type cyclic; }
}
EOF2
}
make_case() { # DIR MODEL [K]
    cp -r "$box/periodic" "$1"
    printf 'endTime 2.16;\ndeltaT 0.012;\nwriteInterval 1.08;\n' > "$1/system/testMode"
    grep -q '#includeIfPresent "testMode"' "$1/system/controlDict" || e2e_fail "the periodic case has no testMode hook"
    e2e_add_entry "$1/system/fiberCloud" "flow            frozen;"
    e2e_add_entry "$1/system/fiberCloud" "dispersion      $2;"
    e2e_add_entry "$1/system/fiberCloud" "maxFiberFiles   0;"
    e2e_prepare "$1" "$(basename "$1")"
    field "$1/0/U" volVectorField U "[0 1 -1 0 0 0 0]" "(0 0 0)" noSlip
    if [ "${3:-yes}" = yes ]; then
        field "$1/0/k" volScalarField k "[0 2 -2 0 0 0 0]" 1e-4 zeroGradient
        field "$1/0/epsilon" volScalarField epsilon "[0 2 -3 0 0 0 0]" 1e-3 zeroGradient
    fi
}
run() {
    (cd "$1" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$1/log.pisoFoam"; e2e_fail "$(basename "$1"): pisoFoam failed"; }
    (cd "$1" && checkFiberCloudRan log.pisoFoam) || e2e_fail "$(basename "$1"): the fibres did not run"
}
grep -q 'testMode' "$box/periodic/system/controlDict" || e2e_fail "the periodic case reads no testMode"

st="$box/stochastic"
make_case "$st" stochastic
run "$st"
grep -q "dispersion stochastic (seed 1)" "$st/log.pisoFoam" || e2e_fail "the log does not name the dispersion"
spread="$(python3 - "$st" "$E2E_ROOT/tests/e2e" <<'PY'
import math, pathlib, sys
sys.path.insert(0, sys.argv[2])
from check_fields import read_list
def centres(time):
    d = pathlib.Path(sys.argv[1], time, "lagrangian", "fibers")
    ids = [int(x) for x in read_list(d / "fiberId", 1)]
    pos = read_list(d / "unwrappedCentre", 3)
    sums = {}
    for f, p in zip(ids, pos):
        s = sums.setdefault(f, [0.0, 0.0, 0.0, 0])
        for k in range(3):
            s[k] += p[k]
        s[3] += 1
    return {f: [s[k] / s[3] for k in range(3)] for f, s in sums.items()}
first, last = centres("0"), centres("2.16")
if len(first) != 200 or sorted(first) != sorted(last):
    sys.exit(f"{len(first)} fibres at 0, {len(last)} at 2.16")
sq = [(last[f][k] - first[f][k]) ** 2 for f in first for k in (0, 2)]
mean = sum(sq) / len(sq)
k, dt, eddies = 1e-4, 0.012, 20
expected = eddies * (2 * k / 9) * (9 * dt) ** 2
tol = 4 * math.sqrt(2 / len(sq))
ratio = mean / expected
print(f"{mean:.4e} {expected:.4e} {ratio:.4f} {tol:.3f}")
sys.exit(0 if abs(ratio - 1) <= tol else 1)
PY
)" || e2e_fail "stochastic: <dx^2>, expected, ratio, tolerance: $spread"

par="$box/stochastic2"
make_case "$par" stochastic
(cd "$par" && decomposePar > log.decomposePar 2>&1) || e2e_fail "decomposePar failed"
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
same="$(python3 - "$st" "$par" <<'PY'
import pathlib, sys
def rows(case):
    f = sorted(pathlib.Path(case, "postProcessing", "fibers").glob("*/fibers.dat"))[0]
    return [[float(x) for x in l.split()[:1] + l.split()[1:2] + l.split()[10:13]]
            for l in f.read_text().splitlines() if l.strip() and not l.startswith("#")]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if len(a) != len(b):
    sys.exit(f"rows {len(a)} and {len(b)}")
worst = max(max(abs(x - y) for x, y in zip(r[2:], s[2:])) for r, s in zip(a, b))
print(f"{worst:.2e}")
sys.exit(0 if worst <= 1e-12 else 1)
PY
)" || e2e_fail "2 processors against serial: centres differ by $same m"

gr="$box/gradient"
make_case "$gr" gradient
run "$gr"
moved="$(python3 - "$gr" <<'PY'
import pathlib, sys
rows = [l.split() for l in sorted(pathlib.Path(sys.argv[1], "postProcessing", "fibers").glob("*/fibers.dat"))[0].read_text().splitlines()
        if l.strip() and not l.startswith("#")]
first, worst = {}, 0.0
for r in rows:
    f, c = int(r[1]), [float(x) for x in r[10:13]]
    first.setdefault(f, c)
    worst = max(worst, max(abs(a - b) for a, b in zip(c, first[f])))
print(f"{worst:.2e}")
sys.exit(0 if worst < 1e-9 else 1)
PY
)" || e2e_fail "gradient with a uniform k moved fibres by up to $moved m"

nok="$box/nok"
make_case "$nok" stochastic no
if (cd "$nok" && pisoFoam > log.pisoFoam 2>&1); then
    e2e_fail "dispersion without k and epsilon ran"
fi
grep -q "needs the fields k and epsilon (or omega)" "$nok/log.pisoFoam" || { tail -n 12 "$nok/log.pisoFoam"; e2e_fail "without k: the error does not name the fields"; }
e2e_pass "stochastic: <dx^2> $(echo "$spread" | awk '{print $1" m2 against "$2" (ratio "$3", tolerance "$4")"}'); 2 processors = serial ($same m); gradient with uniform k moves nothing ($moved m); no k refused"
