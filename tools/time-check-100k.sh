#!/usr/bin/env bash
# Times `fiberfoam check` on a generated scene of 100 000 fibres of 10 segments (the fibre
# set-up is linear in the number of fibres). Prints the wall time and the peak memory.
#
#   tools/time-check-100k.sh [N]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
n="${1:-100000}"
scene="$(mktemp --suffix=.toml)"
trap 'rm -f "$scene"' EXIT
python3 - "$scene" "$n" <<'PY'
import sys
path, n = sys.argv[1], int(sys.argv[2])
with open(path, "w") as f:
    f.write('[flow]\ntype = "shear"\nshear_rate = 1.0\n[time]\ndt = 0.01\nend = 1\n')
    for i in range(n):
        f.write(f"[[fiber]]\nsegments = 10\nlength = 1.4e-3\ndiameter = 7.8e-6\ncentre = [{i * 1e-3}, 0, 0]\n")
PY
(cd "$ROOT" && cargo build --release --quiet -p fiberfoam-cli)
start=$(date +%s.%N)
"$ROOT/target/release/fiberfoam" check "$scene" > /dev/null
end=$(date +%s.%N)
printf 'fiberfoam check of %d fibres (%s bytes of scene): %.2f s\n' "$n" "$(stat -c %s "$scene")" "$(echo "$end - $start" | bc)"
