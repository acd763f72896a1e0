#!/usr/bin/env bash
# Install what fiberfoam's OpenFOAM side needs on Debian 12 (bookworm).
#
#   tools/install-dependencies.sh [openfoam|openfoam-headers|cmake|paraview|all]...
#
# Steps (default: all):
#   openfoam          OpenFOAM v1912 from Debian's packages (solvers in /usr/bin,
#                     libraries in /usr/lib, etc tree in /usr/share/openfoam) and its
#                     tutorials (openfoam-examples, /usr/share/doc/openfoam-examples/examples).
#   openfoam-headers  Debian's package ships no headers: fetch Debian's source package of
#                     the same version into the cache folder, extract the trees the adapter
#                     compiles against and create their lnInclude folders.
#   cmake             cmake (and g++/make when missing).
#   paraview          ParaView with its Python (pvbatch) and a virtual X server (xvfb-run).
#
# Each step skips what is already present. The cache folder is
#   ${FIBERFOAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fiberfoam}
# and lies outside the repository.
set -euo pipefail

CACHE="${FIBERFOAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fiberfoam}"
HEADERS_DIR="$CACHE/openfoam-src"
HEADERS_MARKER="$HEADERS_DIR/.fiberfoam-headers-ready"
DEBSRC_FILE=/etc/apt/sources.list.d/fiberfoam-deb-src.sources

export DEBIAN_FRONTEND=noninteractive

say()  { printf '[install-dependencies] %s\n' "$*"; }
fail() { printf '[install-dependencies] ERROR: %s\n' "$*" >&2; exit 1; }
trap 'fail "unexpected failure at line $LINENO: $BASH_COMMAND"' ERR

usage() {
    awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
}

# Run a command as root (directly, or through sudo when available).
as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo "$@"
    else
        fail "'$*' needs root and sudo is not available; run this script as root"
    fi
}

APT_UPDATED=0
apt_update_once() {
    if [ "$APT_UPDATED" -eq 0 ]; then
        say "apt-get update"
        as_root apt-get update -qq || fail "apt-get update failed (network or apt sources?)"
        APT_UPDATED=1
    fi
}

apt_install() {
    apt_update_once
    say "apt-get install -y $*"
    as_root apt-get install -y -qq "$@" \
        || fail "apt-get install $* failed (see apt's messages above)"
}

# OpenFOAM's own tutorials (tutorials/pitzDaily starts from pitzDaily's case files).
OPENFOAM_EXAMPLES=/usr/share/doc/openfoam-examples/examples

step_openfoam() {
    if [ -x /usr/bin/simpleFoam ] && [ -d "$OPENFOAM_EXAMPLES" ]; then
        say "openfoam: present ($(dpkg-query -W -f='${Version}' openfoam 2>/dev/null || echo 'version unknown'), tutorials in $OPENFOAM_EXAMPLES)"
        return
    fi
    say "openfoam: installing Debian's OpenFOAM v1912 package and its tutorials (openfoam-examples)"
    apt_install openfoam openfoam-examples
    [ -x /usr/bin/simpleFoam ] || fail "openfoam: installed, but /usr/bin/simpleFoam is still missing"
    [ -d "$OPENFOAM_EXAMPLES" ] || fail "openfoam: openfoam-examples installed, but $OPENFOAM_EXAMPLES is missing"
    say "openfoam: installed $(dpkg-query -W -f='${Version}' openfoam)"
}

# Add a deb-src entry derived from the machine's own deb822 sources file.
ensure_deb_src() {
    if grep -qsE '^Types:.*deb-src' /etc/apt/sources.list.d/*.sources \
       || grep -qsE '^deb-src ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list; then
        return
    fi
    local src=/etc/apt/sources.list.d/debian.sources
    [ -r "$src" ] || fail "openfoam-headers: no deb-src entry and no $src to derive one from; add a deb-src line for Debian's main archive by hand"
    say "openfoam-headers: adding $DEBSRC_FILE (copy of $src with Types: deb-src)"
    sed -e 's/^Types:.*/Types: deb-src/' "$src" | as_root tee "$DEBSRC_FILE" >/dev/null
    APT_UPDATED=0   # the new entry needs its own update
}

step_openfoam_headers() {
    if [ -f "$HEADERS_MARKER" ]; then
        say "openfoam-headers: present ($HEADERS_DIR)"
        return
    fi
    command -v tar >/dev/null && command -v bzip2 >/dev/null \
        || apt_install bzip2
    mkdir -p "$CACHE" || fail "openfoam-headers: cannot create cache folder $CACHE"

    local tarball
    tarball=$(ls "$CACHE"/openfoam_*.orig.tar.bz2 2>/dev/null | head -n1 || true)
    if [ -z "$tarball" ]; then
        ensure_deb_src
        apt_update_once
        local version=""
        version=$(dpkg-query -W -f='${Version}' openfoam 2>/dev/null || true)
        say "openfoam-headers: downloading Debian's openfoam source package${version:+ $version} into $CACHE"
        # Download as root into the cache folder; apt's sandbox user may not write there.
        ( cd "$CACHE" && as_root apt-get source -qq --download-only "openfoam${version:+=$version}" ) \
            || fail "openfoam-headers: 'apt-get source --download-only openfoam' failed (deb-src entry, network?)"
        tarball=$(ls "$CACHE"/openfoam_*.orig.tar.bz2 2>/dev/null | head -n1 || true)
        [ -n "$tarball" ] || fail "openfoam-headers: the source package holds no openfoam_*.orig.tar.bz2"
    fi

    say "openfoam-headers: extracting the needed trees of $(basename "$tarball")"
    local stage="$CACHE/extract.tmp" top
    rm -rf "$stage" && mkdir -p "$stage"
    tar xjf "$tarball" -C "$stage" --wildcards \
        '*/src/OpenFOAM/*' '*/src/OSspecific/*' '*/src/finiteVolume/*' \
        '*/src/meshTools/*' '*/src/lagrangian/basic/*' '*/wmake/*' '*/etc/*' '*/bin/tools/*' \
        || fail "openfoam-headers: extracting $tarball failed"
    top=$(cd "$stage" && ls)
    [ -n "$top" ] && [ -d "$stage/$top/src/OpenFOAM" ] \
        || fail "openfoam-headers: $tarball does not hold one top folder with src/OpenFOAM"
    rm -rf "${CACHE:?}/$top"
    mv "$stage/$top" "$CACHE/$top" && rmdir "$stage"
    ln -sfn "$top" "$HEADERS_DIR"

    say "openfoam-headers: creating lnInclude folders"
    local lib
    for lib in OpenFOAM OSspecific/POSIX finiteVolume meshTools lagrangian/basic; do
        ( cd "$HEADERS_DIR/src/$lib" \
          && WM_PROJECT_DIR="$CACHE/$top" WM_DIR="$CACHE/$top/wmake" \
             "$CACHE/$top/wmake/wmakeLnInclude" -silent . ) \
            || fail "openfoam-headers: wmakeLnInclude failed in src/$lib"
    done
    [ -f "$HEADERS_DIR/src/OpenFOAM/lnInclude/fvCFD.H" ] \
        || [ -f "$HEADERS_DIR/src/finiteVolume/lnInclude/fvCFD.H" ] \
        || fail "openfoam-headers: fvCFD.H not found in the prepared lnInclude folders"
    date -u +%FT%TZ > "$HEADERS_MARKER"
    say "openfoam-headers: ready in $HEADERS_DIR/src"
}

step_cmake() {
    local missing=()
    command -v cmake >/dev/null 2>&1 || missing+=(cmake)
    command -v g++   >/dev/null 2>&1 || missing+=(g++)
    command -v make  >/dev/null 2>&1 || missing+=(make)
    if [ "${#missing[@]}" -eq 0 ]; then
        say "cmake: present ($(cmake --version | head -n1))"
        return
    fi
    say "cmake: installing ${missing[*]}"
    apt_install "${missing[@]}"
}

step_paraview() {
    # pvbatch alone is not enough: without python3-paraview it cannot import paraview.simple.
    local pkgs=(paraview python3-paraview xvfb xauth) missing=() p
    for p in "${pkgs[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ "${#missing[@]}" -eq 0 ] && command -v pvbatch >/dev/null 2>&1 \
        && command -v xvfb-run >/dev/null 2>&1; then
        say "paraview: present (pvbatch with paraview.simple, xvfb-run)"
        return
    fi
    say "paraview: installing ${missing[*]:-paraview} (ParaView, its Python and a virtual X server; about 440 MB)"
    apt_install "${missing[@]:-paraview}"
    command -v pvbatch >/dev/null 2>&1 || fail "paraview: installed, but pvbatch is still missing"
}

[ "$#" -gt 0 ] || set -- all
for arg in "$@"; do
    case "$arg" in
        openfoam|openfoam-headers|cmake|paraview|all) ;;
        -h|--help) usage; exit 0 ;;
        *) usage >&2; fail "unknown step '$arg' (allowed: openfoam openfoam-headers cmake paraview all)" ;;
    esac
done
for arg in "$@"; do
    case "$arg" in
        openfoam)         step_openfoam ;;
        openfoam-headers) step_openfoam_headers ;;
        cmake)            step_cmake ;;
        paraview)         step_paraview ;;
        all)              step_openfoam; step_openfoam_headers; step_cmake; step_paraview ;;
    esac
done
say "done"
