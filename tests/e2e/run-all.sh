#!/usr/bin/env bash
# Run every end-to-end test (tests/e2e/test_*.sh) and summarise.
#
#   tests/e2e/run-all.sh [PATTERN]     only the tests whose file name contains PATTERN
#
# Each test prints one PASS/FAIL line and exits non-zero on failure; its full output
# goes to $E2E_LOG_DIR/<test>.log (default: a temporary folder, printed at the end).
# The last line is "N passed, M failed"; the exit code is non-zero when M > 0.
set -uo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
pattern="${1:-}"
logs="${E2E_LOG_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-e2e-logs.XXXXXX")}"
mkdir -p "$logs"

passed=0
failed=0
failures=()
start=$SECONDS
for test in "$here"/test_*.sh; do
    name="$(basename "$test" .sh)"
    case "$name" in *"$pattern"*) ;; *) continue ;; esac
    log="$logs/$name.log"
    bash "$test" > "$log" 2>&1
    rc=$?
    # The test's own verdict line; a test without one, or whose exit code
    # disagrees with it, has failed.
    verdict="$(grep -E "^(PASS|FAIL): ${name#test_}: " "$log" | tail -n 1)"
    if [ -z "$verdict" ]; then
        verdict="FAIL: $name: no verdict line, exit code $rc (see $log)"
        tail -n 20 "$log"
    elif [ "$rc" -ne 0 ] && [ "${verdict#PASS}" != "$verdict" ]; then
        verdict="FAIL: $name: exit code $rc after '$verdict' (see $log)"
    fi
    if [ "$rc" -eq 0 ] && [ "${verdict#PASS}" != "$verdict" ]; then
        passed=$((passed + 1))
    else
        failed=$((failed + 1))
        failures+=("$name")
    fi
    echo "$verdict"
done

echo "logs in $logs; total $((SECONDS - start)) s"
[ "$failed" -eq 0 ] || echo "failed: ${failures[*]}"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
