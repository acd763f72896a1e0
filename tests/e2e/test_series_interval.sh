#!/usr/bin/env bash
# End-to-end test: the time series interval. shearBox/rigid for 20 s (400 steps of
# 0.05 s, written every 10 s) without seriesInterval writes one row per fibre at each
# of the solver's write times (t = 10 and 20); with seriesInterval 40 one every 40
# steps (t = 2, 4, ..., 20).
. "$(dirname "$0")/common.sh"
e2e_init series_interval
e2e_need pisoFoam blockMesh postProcess foamDictionary python3
e2e_copy_cases
. "$E2E_TMP/shearBox/shearBoxFunctions"
loadFoamEnvironment
useFiberfoamLibrary

for interval in default 40; do
    dir="$E2E_TMP/shearBox/interval-$interval"
    e2e_rigid_case "$dir" 20
    if [ "$interval" = default ]; then
        new=""
    else
        new="    seriesInterval  $interval;"$'\n'
    fi
    e2e_replace "$dir/system/fiberCloud" "    seriesInterval  1;"$'\n' "$new"
    e2e_prepare "$dir" "$interval"
    (cd "$dir" && pisoFoam > log.pisoFoam 2>&1) || { tail -n 20 "$dir/log.pisoFoam"; e2e_fail "$interval: pisoFoam failed"; }
done

times() {
    python3 - "$1" <<'PY'
import sys, pathlib
f = sorted(pathlib.Path(sys.argv[1], "postProcessing", "fibers").glob("*/fiber0.dat"))[0]
print(" ".join(f"{float(l.split()[0]):g}" for l in f.read_text().splitlines() if l.strip() and not l.startswith("#")))
PY
}
got="$(times "$E2E_TMP/shearBox/interval-default")"
[ "$got" = "10 20" ] || e2e_fail "default interval: rows at t = '$got', expected '10 20' (the write times)"
got40="$(times "$E2E_TMP/shearBox/interval-40")"
expected40="2 4 6 8 10 12 14 16 18 20"
[ "$got40" = "$expected40" ] || e2e_fail "seriesInterval 40: rows at t = '$got40', expected '$expected40'"
e2e_pass "rows at the write times ($got) by default, every 40 steps ($got40) with seriesInterval 40"
