#!/usr/bin/env bash
# Build libfiberFoam.so, the fiberCloud function object, with CMake:
# the Rust core's C ABI (cargo, release) and the OpenFOAM adapter.
#
#   tools/build-adapter.sh [extra cmake configure arguments]
#
# Build folder: <repository>/build (FIBERFOAM_BUILD_DIR to change it).
# Prints the path of the library; use it in system/controlDict as
#   libs ("<path>/libfiberFoam.so");
# or put its folder on LD_LIBRARY_PATH and write libs ("libfiberFoam.so");
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${FIBERFOAM_BUILD_DIR:-$ROOT/build}"

say()  { printf '[build-adapter] %s\n' "$*"; }
fail() { printf '[build-adapter] ERROR: %s\n' "$*" >&2; exit 1; }

# shellcheck source=tools/foam-env.sh
source "$ROOT/tools/foam-env.sh"

# --- diagnose the environment before CMake does --------------------------------------
if [ -z "${WM_PROJECT_DIR:-}" ]; then
    fail "no OpenFOAM: neither a sourced OpenFOAM environment (WM_PROJECT_DIR) nor Debian's
    package (/usr/share/openfoam). Run: tools/install-dependencies.sh openfoam openfoam-headers"
fi
if [ -z "${FOAM_SRC:-}" ] || [ ! -d "$FOAM_SRC/OpenFOAM/lnInclude" ]; then
    fail "no OpenFOAM headers (FOAM_SRC='${FOAM_SRC:-}' has no OpenFOAM/lnInclude).
    With Debian's package: tools/install-dependencies.sh openfoam-headers
    With an own OpenFOAM build: source its etc/bashrc (and build it: ./Allwmake)"
fi
if [ ! -e "${FOAM_LIBBIN:-/usr/lib}/libOpenFOAM.so" ]; then
    fail "no libOpenFOAM.so in FOAM_LIBBIN='${FOAM_LIBBIN:-}'.
    With Debian's package: tools/install-dependencies.sh openfoam"
fi
command -v cmake >/dev/null 2>&1 || fail "cmake not found: tools/install-dependencies.sh cmake"
command -v cargo >/dev/null 2>&1 || [ -x "$HOME/.cargo/bin/cargo" ] \
    || fail "cargo not found: install Rust (rustup) or put cargo on PATH"

say "OpenFOAM: WM_PROJECT_DIR=$WM_PROJECT_DIR FOAM_SRC=$FOAM_SRC FOAM_LIBBIN=$FOAM_LIBBIN"
say "configuring in $BUILD"
cmake -S "$ROOT/foam-adapter" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release "$@" \
    || fail "CMake configuration failed (see above)"
say "building"
cmake --build "$BUILD" --parallel "$(nproc 2>/dev/null || echo 2)" \
    || fail "build failed (see above)"

LIB="$BUILD/libfiberFoam.so"
[ -f "$LIB" ] || fail "build finished but $LIB is missing"
say "built $LIB"
echo "$LIB"
