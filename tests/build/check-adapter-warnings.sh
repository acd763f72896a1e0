#!/usr/bin/env bash
# Builds the function object from scratch and fails on any compiler warning from our sources
# (the CMake build uses -Wall -Wextra; OpenFOAM's own headers are system headers).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
log="$(mktemp)"
build="$ROOT/build"
rm -rf "$build/CMakeFiles/fiberFoam.dir"
if ! "$ROOT/tools/build-adapter.sh" 2>&1 | tee "$log"; then
    echo "FAIL: the function object does not build"
    exit 1
fi
# cargo's future-incompatibility notice about dependencies (nom, quick-xml under vtkio) is not a
# compiler warning from our sources.
if grep -E "warning:" "$log" | grep -v "packages contain code that will be rejected by a future version of Rust"; then
    echo "FAIL: compiler warnings in the function object build"
    exit 1
fi
echo "PASS: libfiberFoam.so builds without warnings"
