# Environment for running OpenFOAM's solvers and building fiberfoam's adapter.
#
#   source tools/foam-env.sh
#
# With a sourced OpenFOAM environment (etc/bashrc of an OpenFOAM installation) nothing
# of it is changed: only variables that are unset get a value.
# Without one, this selects Debian's OpenFOAM v1912 package (solvers in /usr/bin,
# libraries in /usr/lib, etc tree in /usr/share/openfoam) and the headers prepared by
# tools/install-dependencies.sh openfoam-headers.
#
# Exports:
#   FIBERFOAM_CACHE  cache folder outside the repository
#                    (default ${XDG_CACHE_HOME:-$HOME/.cache}/fiberfoam)
#   WM_PROJECT_DIR   /usr/share/openfoam (the solvers find their etc/controlDict there)
#   FOAM_SRC         $FIBERFOAM_CACHE/openfoam-src/src when the headers are prepared
#   FOAM_LIBBIN      /usr/lib
# This file is meant to be sourced: it sets no shell options and never exits.

export FIBERFOAM_CACHE="${FIBERFOAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fiberfoam}"

if [ -z "${WM_PROJECT_DIR:-}" ] && [ -d /usr/share/openfoam/etc ]; then
    export WM_PROJECT_DIR=/usr/share/openfoam
fi

if [ -z "${FOAM_SRC:-}" ] && [ -d "$FIBERFOAM_CACHE/openfoam-src/src/OpenFOAM/lnInclude" ]; then
    export FOAM_SRC="$FIBERFOAM_CACHE/openfoam-src/src"
fi

if [ -z "${FOAM_LIBBIN:-}" ]; then
    export FOAM_LIBBIN=/usr/lib
fi

if [ -z "${WM_PROJECT_DIR:-}" ]; then
    echo "foam-env.sh: no OpenFOAM found (no WM_PROJECT_DIR, no /usr/share/openfoam);" \
         "run tools/install-dependencies.sh openfoam or source your OpenFOAM's etc/bashrc" >&2
elif [ -z "${FOAM_SRC:-}" ]; then
    echo "foam-env.sh: no OpenFOAM headers (FOAM_SRC unset, none prepared in" \
         "$FIBERFOAM_CACHE/openfoam-src); solvers run, but building the adapter needs" \
         "tools/install-dependencies.sh openfoam-headers" >&2
fi
