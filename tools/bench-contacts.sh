#!/usr/bin/env bash
# The cost of contacts between fibres per segment-step, in the runner's core: a
# dense periodic Lees-Edwards box in simple shear, fibres of 5 segments, L/d = 50,
# at the crowding number N = 60, placed at random without overlaps (seeded), one
# thread, the constraint model without friction (rust-core/fiber/examples/
# bench_contacts.rs). A figure-printing benchmark, not a test.
#
#   tools/bench-contacts.sh [--fibres "1000 10000"] [--steps S] [--warmup W] [--crowding N]
#
#   --fibres LIST  the box sizes, in fibres (default "1000 10000")
#   --steps S      timed steps of g dt = 0.02 (default 20)
#   --warmup W     steps before the timed ones (default 10)
#   --crowding N   the crowding number (default 60)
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
while [ $# -gt 0 ]; do
    case "$1" in
        --fibres) fibres="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --warmup) warmup="$2"; shift 2 ;;
        --crowding) crowding="$2"; shift 2 ;;
        *) echo "usage: $0 [--fibres LIST] [--steps S] [--warmup W] [--crowding N]" >&2; exit 2 ;;
    esac
done
cd "$ROOT"
cargo build --release -p fiberfoam-core --example bench_contacts
bin="${CARGO_TARGET_DIR:-$ROOT/target}/release/examples/bench_contacts"
for n in $fibres; do
    "$bin" "$n" "$steps" "$warmup" "$crowding"
done
