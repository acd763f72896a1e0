#!/usr/bin/env bash
# End-to-end test: a suspension of 120 fibres (random directions, seed 3,
# centres at random in |x|, |z| < 2 mm, |y| < 0.2 mm) in the shear box of
# shearBox/rigid, frozen shear flow, serial against decomposed on 2 ranks
# (method simple, split at x = 0) for 2 s (40 steps; the fibres move up to
# 1.9 mm along x, so they stay clear of the x patches, which are cyclic).
# Fibres that cross x = 0 change owner, so the places a processor frees are
# reused by fibres it receives. Every row of
# every fibre (end-to-end vector) equals the serial run's to 1e-10 of the fibre
# length, the same fibres are removed at the walls, and the reconstructed cloud
# at t = 2 holds the segments of the fibres that remain.
. "$(dirname "$0")/common.sh"
e2e_init parallel_many
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar reconstructPar mpirun python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

for mode in serial parallel; do
    dir="$E2E_TMP/shearBox/$mode"
    e2e_rigid_case "$dir" 2
    sed -i "s/^writeInterval .*/writeInterval   1;/" "$dir/system/controlDict"
    cat > "$dir/system/fiberCloud" <<'EOD'
fibers
{
    type            fiberCloud;
    libs            ("libfiberFoam.so");
    seriesInterval  1;
    maxFiberFiles   0;
    writeVTK        no;
    rhoInf          $density;
    flow            frozen;
    fiberProperties
    {
        segments        10;
        length          1.4e-3;
        diameter        7.8e-6;
        density         1380;
        youngsModulus   2e9;
    }
    generate
    {
        number  120;
        seed    3;
        box     ((-2e-3 -2e-4 -2e-3) (2e-3 2e-4 2e-3));
    }
}
EOD
    e2e_prepare "$dir" "$mode"
done

ser="$E2E_TMP/shearBox/serial"
par="$E2E_TMP/shearBox/parallel"
(cd "$ser" && pisoFoam > log.pisoFoam 2>&1) \
    || { tail -n 20 "$ser/log.pisoFoam"; e2e_fail "serial pisoFoam failed"; }
(cd "$par" && decomposePar > log.decomposePar 2>&1) \
    || { tail -n 20 "$par/log.decomposePar"; e2e_fail "decomposePar failed"; }
(cd "$par" && mpirun --allow-run-as-root --oversubscribe -np 2 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$par/log.pisoFoam"; e2e_fail "mpirun -np 2 pisoFoam -parallel failed"; }
handed="$(sed -n 's/.*fibres handed to another processor \([0-9][0-9]*\).*/\1/p' "$par/log.pisoFoam" | tail -n 1)"
[ "${handed:-0}" -ge 10 ] \
    || e2e_fail "only ${handed:-no} hand-overs between the processors: the test does not cover changes of owner"
spread="$(sed -n 's/.*fibres per processor from \([0-9]*\) to \([0-9]*\).*/\1 \2/p' "$par/log.pisoFoam" | head -n 1)"
(cd "$par" && reconstructPar -latestTime > log.reconstructPar 2>&1) \
    || { tail -n 20 "$par/log.reconstructPar"; e2e_fail "reconstructPar failed"; }

result="$(python3 - "$ser" "$par" <<'PY'
import pathlib, sys
L = 1.4e-3
def rows(case):
    files = sorted(pathlib.Path(case, "postProcessing", "fibers").glob("*/fibers.dat"))
    if not files:
        sys.exit(f"no postProcessing/fibers/*/fibers.dat in {case}")
    out = {}
    for line in files[0].read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            r = [float(x) for x in line.split()]
            out[(round(r[0], 6), int(r[1]))] = r[3:6]
    return out
def removed(case):
    files = sorted(pathlib.Path(case, "postProcessing", "fibers").glob("*/escaped.dat"))
    if not files:
        return []
    return sorted(int(l.split()[1]) for l in files[0].read_text().splitlines()
                  if l.strip() and not l.startswith("#"))
def segments(case, time):
    n = 0
    for d in [pathlib.Path(case, time, "lagrangian", "fibers")]:
        text = (d / "positions").read_text().splitlines()
        for line in text:
            if line.strip().isdigit():
                n = int(line.strip())
                break
    return n
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if set(a) != set(b):
    sys.exit(f"rows differ: serial {len(a)}, parallel {len(b)}, only serial {len(set(a) - set(b))}, only parallel {len(set(b) - set(a))}")
fibres = {k[1] for k in a}
if len(a) < 40 * 100:
    sys.exit(f"only {len(a)} rows")
worst = max(max(abs(x - y) for x, y in zip(a[k], b[k])) for k in a) / L
ra, rb = removed(sys.argv[1]), removed(sys.argv[2])
if ra != rb:
    sys.exit(f"removed fibres differ: serial {ra}, parallel {rb}")
ns, nr = segments(sys.argv[1], "2"), segments(sys.argv[2], "2")
if ns != nr or ns != 10 * (120 - len(ra)):
    sys.exit(f"segments at t = 2: serial {ns}, reconstructed {nr}, expected {10 * (120 - len(ra))}")
print(f"{worst:.3e} {len(a)} {len(fibres)} {len(ra)} {nr}")
PY
)" || e2e_fail "comparing serial and parallel: $result"
read -r err nrows nfib nrem nseg <<< "$result"
python3 -c "import sys; sys.exit(0 if $err <= 1e-10 else 1)" \
    || e2e_fail "120 fibres, 2 ranks vs serial: max |e_par - e_ser| / L = $err (tolerance 1e-10)"
e2e_pass "120 fibres, 2 ranks (${spread% *} and ${spread#* } fibres at the start; $handed hand-overs) vs serial: max |e_par - e_ser| / L = $err over $nrows rows of $nfib fibres (tolerance 1e-10); $nrem removed at the walls in both; reconstructed cloud at t = 2: $nseg segments"
