#!/bin/sh
# Builds the fiberfoam C ABI as a static library, compiles the fake solver against it with
# warnings as errors, runs it under AddressSanitizer + UndefinedBehaviorSanitizer and, when
# valgrind is installed, also under valgrind (which sees reads of uninitialised memory that
# ASan does not). If the sanitizer build cannot be linked or started with the Rust library,
# valgrind alone is used. Also compiles the header alone as C and as C++.
# Exits non-zero on any failure.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
include="$root/rust-core/capi/include"
target="${CARGO_TARGET_DIR:-$root/target}"
lib="$target/release/libfiberfoam_capi.a"
build=$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-capi-test.XXXXXX")
trap 'rm -rf "$build"' EXIT INT TERM

CC=${CC:-gcc}
CXX=${CXX:-g++}
fail() { echo "run.sh: FAIL: $*" >&2; exit 1; }

echo "== cargo build --release -p fiberfoam-capi"
(cd "$root" && cargo build --release -p fiberfoam-capi) || fail "cargo build of fiberfoam-capi"
[ -f "$lib" ] || fail "no static library at $lib"

echo "== header alone as C11 and as C++11"
printf '#include "fiberfoam.h"\n' > "$build/header_only.c"
$CC -std=c11 -Wall -Wextra -Werror -pedantic -fsyntax-only -I"$include" "$build/header_only.c" \
  || fail "fiberfoam.h does not compile as C11"
$CXX -std=c++11 -Wall -Wextra -Werror -pedantic -fsyntax-only -x c++ -I"$include" \
  "$build/header_only.c" || fail "fiberfoam.h does not compile as C++"

cflags="-std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -pedantic -g -I$include"
libs="$lib -lpthread -ldl -lm"

echo "== fake solver under AddressSanitizer + UndefinedBehaviorSanitizer"
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
sanitized=no
if $CC $cflags $san "$here/fake_solver.c" $libs -o "$build/fake_solver_asan"; then
  status=0
  ASAN_OPTIONS=detect_leaks=1 "$build/fake_solver_asan" "$build/scratch-asan" \
    > "$build/asan.log" 2>&1 || status=$?
  cat "$build/asan.log"
  if [ "$status" -eq 0 ]; then
    sanitized=yes
    echo "fake solver under ASan/UBSan: OK"
  elif grep -q -e "passed, [0-9]* failed" -e "ERROR: AddressSanitizer" -e "ERROR: LeakSanitizer" \
       -e "runtime error:" "$build/asan.log"; then
    # The program ran: a failed check or a sanitizer finding.
    fail "fake solver under ASan/UBSan (exit status $status)"
  else
    echo "the sanitized fake solver did not start (exit status $status); using valgrind"
  fi
else
  echo "the sanitized fake solver could not be built with the Rust library; using valgrind"
fi

if command -v valgrind > /dev/null; then
  echo "== fake solver under valgrind"
  $CC $cflags "$here/fake_solver.c" $libs -o "$build/fake_solver" || fail "compiling fake_solver.c"
  valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
    --track-origins=yes "$build/fake_solver" "$build/scratch-valgrind" \
    || fail "fake solver under valgrind"
  echo "fake solver under valgrind: OK"
elif [ "$sanitized" = no ]; then
  fail "neither the sanitizers nor valgrind could run the fake solver"
fi
echo "run.sh: all C ABI checks passed"
