#!/usr/bin/env bash
# The cost of contacts between fibres per segment-step, in the runner's core: a
# dense periodic Lees-Edwards box in simple shear, fibres of 5 segments, L/d = 50,
# at the crowding number N = 60, placed at random without overlaps (seeded), one
# thread, the constraint model without friction (rust-core/fiber/examples/
# bench_contacts.rs). A figure-printing benchmark, not a test.
#
#   tools/bench-contacts.sh [--fibres "1000 10000"] [--steps S] [--warmup W] [--crowding N]
#                           [--instructions]
#
#   --fibres LIST  the box sizes, in fibres (default "1000 10000")
#   --steps S      timed steps of g dt = 0.02 (default 20)
#   --warmup W     steps before the timed ones (default 10)
#   --crowding N   the crowding number (default 60)
#   --instructions also count the instructions under callgrind (valgrind), which
#                  the machine's load does not move: the contacts' step (free step
#                  included, and without it) over the fibre step alone, and the
#                  searches (widenings included) and the solve of the pairs, over all
#                  the steps (warm-up included), each part profiled on its own. About 50
#                  times slower:
#                  1000 fibres take two minutes.
#
# Printed per box: the fibre step alone (contacts off), then with contacts the
# free step, the pair search, the solve (everything else of the contacts' part
# of the step) and the total, each per segment-step (the thread's CPU time, split
# by the wall-clock timers of the step), the ratio of
# contacts (search + solve) to the fibre step alone, the touching pairs and the
# contact points carrying force per fibre, the solver's passes per step, and the
# smallest gap.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fibres="1000 10000"
steps=20
warmup=10
crowding=60
instructions=0
while [ $# -gt 0 ]; do
    case "$1" in
        --instructions) instructions=1; shift ;;
        --fibres) fibres="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --warmup) warmup="$2"; shift 2 ;;
        --crowding) crowding="$2"; shift 2 ;;
        *) echo "usage: $0 [--fibres LIST] [--steps S] [--warmup W] [--crowding N] [--instructions]" >&2; exit 2 ;;
    esac
done
cd "$ROOT"
cargo build --release -p fiberfoam-core --example bench_contacts
bin="${CARGO_TARGET_DIR:-$ROOT/target}/release/examples/bench_contacts"
for n in $fibres; do
    "$bin" "$n" "$steps" "$warmup" "$crowding"
done
[ "$instructions" = 1 ] || exit 0
command -v valgrind >/dev/null && command -v callgrind_annotate >/dev/null || {
    echo "--instructions needs valgrind with callgrind_annotate (apt-get install valgrind)" >&2
    exit 2
}
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for n in $fibres; do
    # One profile per part, each collecting only it: the fibre step alone (the run with contacts
    # off) and the contacts' step, so that the free step is the contacts' run's alone. (A step
    # taken in halves would call the contacts' step again inside it and toggle the collection
    # off there; the benchmark's steps are taken whole.)
    for part in step_plain constraint_step; do
        valgrind --tool=callgrind --callgrind-out-file="$work/cg.$n.$part" \
            --toggle-collect="*::$part" "$bin" "$n" "$steps" "$warmup" "$crowding" >/dev/null 2>&1
        callgrind_annotate --inclusive=yes --threshold=100 "$work/cg.$n.$part" 2>/dev/null \
            >"$work/cg.$n.$part.txt"
    done
    python3 - "$work/cg.$n.step_plain.txt" "$work/cg.$n.constraint_step.txt" "$n" <<'PY'
import re, sys
# Inclusive instructions per function (the largest entry of a name: inlined copies have
# their own lines), and the profile's total.
pattern = re.compile(r"\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+\S+?\.(?:rs|c|h|S):(.*) \[/.*\]$")
total = re.compile(r"\s*([\d,]+)\s+\(\s*100.0%\)\s+PROGRAM TOTALS")
def read(path):
    totals, whole = {}, 0
    for line in open(path):
        t = total.match(line)
        if t:
            whole = int(t.group(1).replace(",", ""))
        m = pattern.match(line)
        if m:
            name = re.sub(r"<impl [^>]*>", "", m.group(2))
            totals[name] = max(totals.get(name, 0), int(m.group(1).replace(",", "")))
    return totals, whole
_, plain = read(sys.argv[1])
totals, step = read(sys.argv[2])
def of(suffix):
    return max([v for k, v in totals.items() if k.endswith(suffix)] + [0])
free = of("CloudStep::advance_to")
if plain == 0 or step == 0:
    sys.exit("callgrind gave no count of the steps")
print(f"{sys.argv[3]} fibres, instructions (millions, all steps): fibre step alone {plain / 1e6:.0f}; "
      f"with contacts {step / 1e6:.0f} (free step {free / 1e6:.0f}, searches "
      f"{(of('PairList::find_each') + of('PairList::widen')) / 1e6:.0f} of which whole searches "
      f"{of('PairList::build') / 1e6:.0f} and widenings {of('PairList::widen') / 1e6:.0f}, "
      f"solves of the pairs {of('::solve_pairs') / 1e6:.0f} of which stepping fibres again "
      f"{of('::restep_fiber') / 1e6:.0f})")
print(f"  contacts' step / fibre step alone: {step / plain:.2f} (without its free step {(step - free) / plain:.2f})")
PY
done
