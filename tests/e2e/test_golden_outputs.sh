#!/usr/bin/env bash
# End-to-end test: the function object's outputs are byte-for-byte those recorded
# in tests/e2e/golden/shearBox.sha256, so that a change meant to move code (not
# results) shows any result it moves. The runs:
# - shearBox/rigid (pisoFoam, one fibre) to t = 10 s: its time series, the cloud
#   and the VTK polylines at t = 10;
# - shearBox/springy to t = 10 s: the same;
# - shearBox/periodic (200 fibres across the cyclic patches) to t = 2 s: the
#   time series of all fibres (one file: more than maxFiberFiles), the cloud at
#   t = 2;
# - shearBox/periodic decomposed onto 3 random-block subdomains (manual), flow
#   frozen, to t = 1 s: the series and the VTK polylines (the master writes
#   them whole) and each processor's cloud at t = 1.
# On a difference the files that differ are listed. A deliberate change of
# results regenerates the record:
#   tests/e2e/test_golden_outputs.sh --update
# (and the commit says which outputs changed and why).
. "$(dirname "$0")/common.sh"
e2e_init golden_outputs
e2e_need pisoFoam blockMesh postProcess foamDictionary decomposePar mpirun python3 sha256sum
update=no
[ "${1:-}" = --update ] && update=yes
golden="$E2E_ROOT/tests/e2e/golden/shearBox.sha256"
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary
box="$E2E_TMP/shearBox"

for c in rigid springy; do
    [ -d "$box/$c" ] || cp -r "$E2E_ROOT/tutorials/shearBox/$c" "$box/$c"
    (cd "$box/$c" && rm -rf 0 [1-9]* postProcessing VTK log.* validation/output)
    printf 'endTime 10;\n' > "$box/$c/system/testMode"
done
printf 'endTime 2;\nwriteInterval 1;\n' > "$box/periodic/system/testMode"
cp -r "$box/periodic" "$box/periodic3"
printf 'endTime 1;\nwriteInterval 1;\n' > "$box/periodic3/system/testMode"
e2e_add_entry "$box/periodic3/system/fiberCloud" "flow            frozen;"
for c in rigid springy periodic periodic3; do
    e2e_prepare "$box/$c" "$c"
done

for c in rigid springy periodic; do
    (cd "$box/$c" && pisoFoam > log.pisoFoam 2>&1) \
        || { tail -n 20 "$box/$c/log.pisoFoam"; e2e_fail "$c: pisoFoam failed"; }
done
p3="$box/periodic3"
e2e_manual_decomposition "$p3" 3 5 3 2 3
(cd "$p3" && decomposePar > log.decomposePar 2>&1 \
    && mpirun --allow-run-as-root --oversubscribe -np 3 pisoFoam -parallel > log.pisoFoam 2>&1) \
    || { tail -n 20 "$p3/log.pisoFoam" "$p3/log.decomposePar" 2>/dev/null; e2e_fail "periodic3: the decomposed run failed"; }

# The outputs, one hash per file, in a fixed order
actual="$E2E_TMP/actual.sha256"
(
    cd "$box"
    {
        for c in rigid springy; do
            find "$c/postProcessing" "$c/10/lagrangian" "$c/VTK" -type f
        done
        find periodic/postProcessing periodic/2/lagrangian -type f
        find periodic3/postProcessing periodic3/VTK periodic3/processor*/1/lagrangian -type f
    } | LC_ALL=C sort | xargs sha256sum
) > "$actual"
nFiles="$(wc -l < "$actual")"
[ "$nFiles" -ge 50 ] || e2e_fail "only $nFiles output files (expected the series, the three clouds and the VTK files)"

if [ "$update" = yes ]; then
    mkdir -p "$(dirname "$golden")"
    cp "$actual" "$golden"
    e2e_pass "recorded $nFiles output hashes in ${golden#$E2E_ROOT/}"
fi
[ -f "$golden" ] || e2e_fail "no record ${golden#$E2E_ROOT/} (make it with --update)"
if ! diff -q "$golden" "$actual" > /dev/null; then
    changed="$( (diff "$golden" "$actual" || true) | sed -n 's/^> [0-9a-f]*  //p')"
    e2e_fail "outputs differ from ${golden#$E2E_ROOT/}: $(printf '%s\n' "$changed" | grep -c .) of $nFiles files: $(printf '%s\n' "$changed" | head -n 10 | tr '\n' ' ')"
fi
e2e_pass "$nFiles output files (rigid, springy and periodic series, clouds and VTK; periodic on 3 manual subdomains) byte-for-byte as recorded"
