#!/usr/bin/env bash
# Build libfiberFoam.so, the fiberCloud function object, and uncoupledFiberFoam,
# the frozen-flow tracker, with CMake: the Rust core's C ABI (cargo, release),
# the OpenFOAM adapter and the application.
#
#   tools/build-adapter.sh [extra cmake configure arguments]
#
# Build folder: <repository>/build (FIBERFOAM_BUILD_DIR to change it); both
# land there (build/libfiberFoam.so, build/uncoupledFiberFoam).
# Then installs the library where OpenFOAM finds a library by its name, so that
# a case loads it as any OpenFOAM library, with libs (fiberFoam); or
# libs ("libfiberFoam.so"); in system/controlDict:
# - $FOAM_USER_LIBBIN, with a sourced OpenFOAM environment (its etc/bashrc puts
#   that folder on LD_LIBRARY_PATH);
# - else (Debian's package, no environment) /usr/local/lib, on the dynamic
#   loader's default path (ldconfig refreshes its cache), when writable;
# - else nowhere: the last line says how to load it.
# and the application where a shell finds it, the same way: $FOAM_USER_APPBIN
# (on PATH with a sourced environment), else /usr/local/bin when writable.
# FIBERFOAM_INSTALL_DIR overrides the library's folder, FIBERFOAM_INSTALL_BIN_DIR
# the application's; FIBERFOAM_INSTALL_DIR=none skips both (and
# FIBERFOAM_INSTALL_BIN_DIR=none the application's alone).
# Prints the path of the built library last.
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
APP="$BUILD/uncoupledFiberFoam"
[ -x "$APP" ] || fail "build finished but $APP is missing"
say "built $APP"

# --- install where OpenFOAM's libs (fiberFoam); finds it ------------------------------
dest="${FIBERFOAM_INSTALL_DIR:-${FOAM_USER_LIBBIN:-}}"
if [ -z "$dest" ] && [ -w /usr/local/lib ]; then
    dest=/usr/local/lib
fi
if [ "$dest" = none ]; then
    say "not installed (FIBERFOAM_INSTALL_DIR=none)"
elif [ -n "$dest" ]; then
    mkdir -p "$dest" || fail "cannot create the install folder $dest"
    # A new file, then renamed over the old one: a solver that has the old
    # library loaded keeps its copy
    install -m 755 "$LIB" "$dest/.libfiberFoam.so.new" \
        && mv -f "$dest/.libfiberFoam.so.new" "$dest/libfiberFoam.so" \
        || fail "cannot install $LIB into $dest"
    if [ "$dest" = /usr/local/lib ] && command -v ldconfig >/dev/null 2>&1; then
        ldconfig || say "ldconfig failed: the loader may not see $dest/libfiberFoam.so until it runs"
    fi
    say "installed $dest/libfiberFoam.so: cases load it with libs (fiberFoam);"
else
    say "not installed (no FOAM_USER_LIBBIN and /usr/local/lib is not writable):"
    say "load it with libs (\"$LIB\"); or put $BUILD on LD_LIBRARY_PATH"
fi

# --- install the tracker where a shell finds it ---------------------------------------
if [ "$dest" = none ]; then
    binDest="${FIBERFOAM_INSTALL_BIN_DIR:-none}"
else
    binDest="${FIBERFOAM_INSTALL_BIN_DIR:-${FOAM_USER_APPBIN:-}}"
fi
if [ -z "$binDest" ] && [ -w /usr/local/bin ]; then
    binDest=/usr/local/bin
fi
if [ "$binDest" = none ]; then
    say "uncoupledFiberFoam not installed: run it as $APP"
elif [ -n "$binDest" ]; then
    mkdir -p "$binDest" || fail "cannot create the install folder $binDest"
    # As the library: a new file renamed over the old one (a running tracker
    # keeps its copy)
    install -m 755 "$APP" "$binDest/.uncoupledFiberFoam.new" \
        && mv -f "$binDest/.uncoupledFiberFoam.new" "$binDest/uncoupledFiberFoam" \
        || fail "cannot install $APP into $binDest"
    say "installed $binDest/uncoupledFiberFoam (the frozen-flow tracker)"
else
    say "uncoupledFiberFoam not installed (no FOAM_USER_APPBIN and /usr/local/bin is"
    say "not writable): run it as $APP"
fi
echo "$LIB"
