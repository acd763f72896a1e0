#!/usr/bin/env bash
# End-to-end test: the points of fibres injected at a patch are uniform over its
# area, and bad injection entries are refused by name. The channel of
# tests/e2e/injection_case.sh has an inlet of 10 x 4 faces graded in y (the last
# row of faces 4 times as tall as the first); 4000 fibres injected there in the first
# two steps. Uniform over the area means uniform in y and z whatever the faces' sizes:
# Kolmogorov-Smirnov of y/H and z/W against U(0, 1), each D below the 0.1 %
# critical value 1.949/sqrt(n) = 0.031, and chi-square of the counts per face
# against n times the face's share of the area below its 0.1 % critical value
# (39 degrees of freedom: 72.1). (Faces drawn with equal probability instead give
# D_y = 0.19 and chi-square 900 on this inlet.) The seed is fixed: the figures are
# the same at every run. Then: misspelt and bad entries, a box outside the mesh,
# and a restart of an injected cloud by a dictionary without 'injection', each
# refused with a message naming the entry or the fix.
. "$(dirname "$0")/common.sh"
. "$(dirname "$0")/injection_case.sh"
e2e_init injection_uniform
e2e_need icoFoam blockMesh topoSet python3
export LD_LIBRARY_PATH="$E2E_ROOT/build${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
check="$E2E_ROOT/tests/e2e/check_injection.py"

u="$E2E_TMP/uniform"
e2e_channel_case "$u" 0.1 \
    "        inlet { type patch; patch inlet; number 4000; duration 0.01; direction (1 0 0); seed 11; }" \
    "fibers { f0 { centre (0.01 0.005 0.002); direction (1 0 0); } }"
e2e_run "$u"
stats="$(python3 "$check" uniform "$u" 10 4 4 0.01 0.004)" || e2e_fail "uniformity: $stats"
b="$(python3 "$check" budget "$u" 0.1 1)" || e2e_fail "budget: $b"

# refused: each a run that must stop with the message given
refused() { # NAME INJECTOR MESSAGE
    local dir="$E2E_TMP/bad-$1"
    e2e_channel_case "$dir" 0.01 "        $2"
    if (cd "$dir" && icoFoam > log.icoFoam 2>&1); then
        e2e_fail "$1: the run did not stop"
    fi
    grep -qF "$3" "$dir/log.icoFoam" \
        || { grep -A4 "FATAL" "$dir/log.icoFoam" | head -n 8; e2e_fail "$1: no '$3' in the log"; }
}
refused misspelt "inlet { type patch; patch inlet; rat 10; duration 1; }" "Unknown entry 'rat' in injector 'inlet' of 'injection' (did you mean 'rate'?)"
refused patch "inlet { type patch; patch inlett; rate 10; duration 1; }" "Entry 'patch' = inlett"
refused both "inlet { type patch; patch inlet; rate 10; number 5; duration 1; }" "needs one of 'rate' (fibres per second) and 'number'"
refused direction "inlet { type patch; patch inlet; rate 10; duration 1; direction sideways; }" "Entry 'direction' = sideways"
refused distribution "inlet { type patch; patch inlet; rate 10; duration 1; lengthDistribution { type gaussian; } }" "Entry 'type' = gaussian"
refused zone "inlet { type cellZone; cellZone nowhere; rate 10; duration 1; }" "Entry 'cellZone' = nowhere"
refused outside "inlet { type box; box ((0.03 0 0) (0.04 0.01 0.004)); number 2; duration 0.005; }" "did not lie wholly inside the mesh in 1000 draws"

# a restart of the injected cloud without 'injection'
python3 - "$u/system/fiberCloud" <<'PY' || e2e_fail "cannot edit the dictionary"
import sys
p = sys.argv[1]
t = open(p).read()
i = t.index("    injection")
open(p, "w").write(t[:i] + "}\n")
PY
sed -i "s/^endTime .*/endTime 0.2;/" "$u/system/controlDict"
if (cd "$u" && icoFoam > log.restart 2>&1); then
    e2e_fail "a restart without 'injection' of a cloud with injected fibres ran"
fi
grep -q "injected 4000 fibres, and this dictionary has no 'injection'" "$u/log.restart" \
    || { grep -A4 FATAL "$u/log.restart" | head; e2e_fail "the restart without 'injection' is not refused by name"; }
e2e_pass "4000 points on the graded inlet: n, D_y, D_z, KS critical, chi-square, critical, largest/smallest face height = $stats; budget $b; 7 bad injectors and a restart without 'injection' refused by name"
