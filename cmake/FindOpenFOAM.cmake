# FindOpenFOAM
# ------------
# Finds an OpenFOAM (openfoam.com) installation to compile and link a function-object
# library against.
#
# Two layouts are accepted:
#   1. A sourced OpenFOAM environment (etc/bashrc): FOAM_SRC and FOAM_LIBBIN are set,
#      with lnInclude folders under FOAM_SRC (as after ./Allwmake).
#   2. Debian's package (apt-get install openfoam): libraries in /usr/lib, no headers; the
#      headers of the same version are prepared by `tools/install-dependencies.sh
#      openfoam-headers` in ${FIBERFOAM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/fiberfoam}
#      /openfoam-src/src (tools/foam-env.sh exports FOAM_SRC and FOAM_LIBBIN for it).
#
# Cache variables (may be set on the command line):
#   OpenFOAM_SRC      folder holding OpenFOAM/lnInclude, finiteVolume/lnInclude, ...
#   OpenFOAM_LIBBIN   folder holding libOpenFOAM.so, libfiniteVolume.so, ...
#   OpenFOAM_API      API number (OPENFOAM macro), e.g. 1912
#   OpenFOAM_LABEL_SIZE   32 or 64   (default $WM_LABEL_SIZE or 32)
#   OpenFOAM_PRECISION    DP or SP   (default $WM_PRECISION_OPTION or DP)
#
# Result:
#   OpenFOAM_FOUND, OpenFOAM_API, OpenFOAM_INCLUDE_DIRS, OpenFOAM_LIBRARIES
#   imported targets OpenFOAM::OpenFOAM, OpenFOAM::meshTools, OpenFOAM::finiteVolume,
#   OpenFOAM::lagrangian. Each carries the compile flags that match the ABI of the
#   libraries (linux64Gcc Opt build rules; the consumer sets C++11, see
#   foam-adapter/CMakeLists.txt) and its include folders, which CMake passes as SYSTEM
#   folders for imported targets, so OpenFOAM's own headers raise no warnings in our code.

include(FindPackageHandleStandardArgs)

# --- where to look -----------------------------------------------------------------
if(DEFINED ENV{FIBERFOAM_CACHE} AND NOT "$ENV{FIBERFOAM_CACHE}" STREQUAL "")
    set(_of_cache "$ENV{FIBERFOAM_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
    set(_of_cache "$ENV{XDG_CACHE_HOME}/fiberfoam")
else()
    set(_of_cache "$ENV{HOME}/.cache/fiberfoam")
endif()

set(_of_src_hints "$ENV{FOAM_SRC}" "${_of_cache}/openfoam-src/src")
set(_of_lib_hints "$ENV{FOAM_LIBBIN}" /usr/lib /usr/lib/openfoam)

find_path(OpenFOAM_SRC
    NAMES OpenFOAM/lnInclude/polyMesh.H
    HINTS ${_of_src_hints}
    NO_DEFAULT_PATH
    DOC "OpenFOAM src folder with lnInclude folders")

find_library(OpenFOAM_OpenFOAM_LIBRARY NAMES OpenFOAM HINTS ${_of_lib_hints} NO_DEFAULT_PATH)
get_filename_component(_of_libdir "${OpenFOAM_OpenFOAM_LIBRARY}" DIRECTORY)
set(OpenFOAM_LIBBIN "${_of_libdir}" CACHE PATH "Folder holding OpenFOAM's libraries")

foreach(_lib finiteVolume meshTools lagrangian)
    find_library(OpenFOAM_${_lib}_LIBRARY NAMES ${_lib}
        HINTS "${OpenFOAM_LIBBIN}" ${_of_lib_hints} NO_DEFAULT_PATH)
endforeach()

# --- version and ABI options ---------------------------------------------------------
if(NOT OpenFOAM_API)
    set(_of_api "")
    if(DEFINED ENV{WM_PROJECT_DIR} AND EXISTS "$ENV{WM_PROJECT_DIR}/META-INFO/api-info")
        file(STRINGS "$ENV{WM_PROJECT_DIR}/META-INFO/api-info" _of_api_line REGEX "^api=")
        string(REGEX REPLACE "^api=([0-9]+).*" "\\1" _of_api "${_of_api_line}")
    endif()
    if(_of_api STREQUAL "" AND "$ENV{WM_PROJECT_VERSION}" MATCHES "^v?([0-9][0-9][0-9][0-9])")
        set(_of_api "${CMAKE_MATCH_1}")
    endif()
    if(_of_api STREQUAL "")
        set(_of_api 1912)   # Debian 12's package
    endif()
    set(OpenFOAM_API "${_of_api}" CACHE STRING "OpenFOAM API number (OPENFOAM macro)")
endif()

if(NOT OpenFOAM_LABEL_SIZE)
    set(OpenFOAM_LABEL_SIZE 32)
    if(DEFINED ENV{WM_LABEL_SIZE} AND NOT "$ENV{WM_LABEL_SIZE}" STREQUAL "")
        set(OpenFOAM_LABEL_SIZE "$ENV{WM_LABEL_SIZE}")
    endif()
endif()
if(NOT OpenFOAM_PRECISION)
    set(OpenFOAM_PRECISION DP)
    if(DEFINED ENV{WM_PRECISION_OPTION} AND NOT "$ENV{WM_PRECISION_OPTION}" STREQUAL "")
        set(OpenFOAM_PRECISION "$ENV{WM_PRECISION_OPTION}")
    endif()
endif()

# --- result --------------------------------------------------------------------------
set(_of_missing "")
foreach(_dir OpenFOAM OSspecific/POSIX finiteVolume meshTools lagrangian/basic)
    if(NOT OpenFOAM_SRC OR NOT IS_DIRECTORY "${OpenFOAM_SRC}/${_dir}/lnInclude")
        list(APPEND _of_missing "${_dir}/lnInclude")
    endif()
endforeach()

if(NOT OpenFOAM_FIND_QUIETLY AND (NOT OpenFOAM_SRC OR NOT OpenFOAM_OpenFOAM_LIBRARY OR _of_missing))
    message(STATUS
        "OpenFOAM not found completely.\n"
        "   headers (OpenFOAM_SRC):     '${OpenFOAM_SRC}' (searched: ${_of_src_hints})\n"
        "   missing lnInclude folders:  ${_of_missing}\n"
        "   libraries (OpenFOAM_LIBBIN): '${OpenFOAM_LIBBIN}' (searched: ${_of_lib_hints})\n"
        "Likely causes:\n"
        "   - Debian's package is not installed: tools/install-dependencies.sh openfoam\n"
        "   - its headers are not prepared (the package ships none):\n"
        "       tools/install-dependencies.sh openfoam-headers\n"
        "   - an own OpenFOAM build is not sourced (source <OpenFOAM>/etc/bashrc), or was\n"
        "     not compiled (no lnInclude folders: run ./Allwmake there)\n"
        "   - a different cache folder was used: set FIBERFOAM_CACHE, or pass\n"
        "     -DOpenFOAM_SRC=<src> -DOpenFOAM_LIBBIN=<lib folder> to cmake")
endif()

set(OpenFOAM_INCLUDE_DIRS "")
foreach(_dir OpenFOAM OSspecific/POSIX finiteVolume meshTools lagrangian/basic)
    list(APPEND OpenFOAM_INCLUDE_DIRS "${OpenFOAM_SRC}/${_dir}/lnInclude")
endforeach()

if(_of_missing)
    set(_of_headers_ok "")
else()
    set(_of_headers_ok TRUE)
endif()

find_package_handle_standard_args(OpenFOAM
    REQUIRED_VARS OpenFOAM_SRC _of_headers_ok OpenFOAM_OpenFOAM_LIBRARY
                  OpenFOAM_finiteVolume_LIBRARY OpenFOAM_meshTools_LIBRARY
                  OpenFOAM_lagrangian_LIBRARY
    VERSION_VAR OpenFOAM_API
    REASON_FAILURE_MESSAGE "see the 'Likely causes' above")

if(OpenFOAM_FOUND)
    set(OpenFOAM_LIBRARIES
        "${OpenFOAM_lagrangian_LIBRARY}" "${OpenFOAM_finiteVolume_LIBRARY}"
        "${OpenFOAM_meshTools_LIBRARY}" "${OpenFOAM_OpenFOAM_LIBRARY}")

    # Compile options matching the ABI of the libraries (wmake's linux64Gcc rules, Opt).
    set(OpenFOAM_COMPILE_OPTIONS
        -m64 -pthread -O3 -ftemplate-depth-100 -fPIC)
    set(OpenFOAM_COMPILE_DEFINITIONS
        OPENFOAM=${OpenFOAM_API} WM_${OpenFOAM_PRECISION}
        WM_LABEL_SIZE=${OpenFOAM_LABEL_SIZE} NoRepository)

    if(NOT TARGET OpenFOAM::OpenFOAM)
        add_library(OpenFOAM::OpenFOAM SHARED IMPORTED)
        set_target_properties(OpenFOAM::OpenFOAM PROPERTIES
            IMPORTED_LOCATION "${OpenFOAM_OpenFOAM_LIBRARY}"
            INTERFACE_INCLUDE_DIRECTORIES
                "${OpenFOAM_SRC}/OpenFOAM/lnInclude;${OpenFOAM_SRC}/OSspecific/POSIX/lnInclude"
            INTERFACE_COMPILE_OPTIONS "${OpenFOAM_COMPILE_OPTIONS}"
            INTERFACE_COMPILE_DEFINITIONS "${OpenFOAM_COMPILE_DEFINITIONS}"
            INTERFACE_LINK_OPTIONS "-m64;-pthread")

        add_library(OpenFOAM::meshTools SHARED IMPORTED)
        set_target_properties(OpenFOAM::meshTools PROPERTIES
            IMPORTED_LOCATION "${OpenFOAM_meshTools_LIBRARY}"
            INTERFACE_INCLUDE_DIRECTORIES "${OpenFOAM_SRC}/meshTools/lnInclude"
            INTERFACE_LINK_LIBRARIES OpenFOAM::OpenFOAM)

        add_library(OpenFOAM::finiteVolume SHARED IMPORTED)
        set_target_properties(OpenFOAM::finiteVolume PROPERTIES
            IMPORTED_LOCATION "${OpenFOAM_finiteVolume_LIBRARY}"
            INTERFACE_INCLUDE_DIRECTORIES "${OpenFOAM_SRC}/finiteVolume/lnInclude"
            INTERFACE_LINK_LIBRARIES "OpenFOAM::meshTools;OpenFOAM::OpenFOAM")

        add_library(OpenFOAM::lagrangian SHARED IMPORTED)
        set_target_properties(OpenFOAM::lagrangian PROPERTIES
            IMPORTED_LOCATION "${OpenFOAM_lagrangian_LIBRARY}"
            INTERFACE_INCLUDE_DIRECTORIES "${OpenFOAM_SRC}/lagrangian/basic/lnInclude"
            INTERFACE_LINK_LIBRARIES "OpenFOAM::finiteVolume;OpenFOAM::OpenFOAM")
    endif()
endif()

mark_as_advanced(OpenFOAM_SRC OpenFOAM_LIBBIN OpenFOAM_OpenFOAM_LIBRARY
    OpenFOAM_finiteVolume_LIBRARY OpenFOAM_meshTools_LIBRARY OpenFOAM_lagrangian_LIBRARY)
