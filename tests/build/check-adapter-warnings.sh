#!/usr/bin/env bash
# Builds the function object and the tracker (uncoupledFiberFoam) from scratch and fails on
# any compiler warning from our sources (the CMake build uses -Wall -Wextra for both;
# OpenFOAM's own headers are system headers).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
log="$(mktemp)"
build="$ROOT/build"
rm -rf "$build/CMakeFiles/fiberFoam.dir" "$build/CMakeFiles/uncoupledFiberFoam.dir"
if ! "$ROOT/tools/build-adapter.sh" 2>&1 | tee "$log"; then
    echo "FAIL: the function object or the tracker does not build"
    exit 1
fi
# Cargo's note about dependencies that a future Rust will reject (printed whenever cargo
# compiles part of the graph) is not a warning of the function object's build.
if grep -E "warning:" "$log" | grep -v "packages contain code that will be rejected by a future version of Rust"; then
    echo "FAIL: compiler warnings in the function object or tracker build"
    exit 1
fi
# wmake's Make/files lists the same sources as the CMake build (a file left out builds
# with CMake and fails to link with wmake)
missing="$(python3 - "$ROOT/foam-adapter" <<'PY'
import re, sys
root = sys.argv[1]
cmake = re.search(r"set\(FIBERFOAM_SOURCES\n(.*?)\)", open(f"{root}/CMakeLists.txt").read(), re.S)
wmake = set(open(f"{root}/Make/files").read().split())
print(" ".join(s for s in cmake.group(1).split() if s not in wmake))
PY
)"
if [ -n "$missing" ]; then
    echo "FAIL: foam-adapter/Make/files lacks sources the CMake build has: $missing"
    exit 1
fi
echo "PASS: libfiberFoam.so and uncoupledFiberFoam build without warnings; Make/files lists the CMake build's sources"
