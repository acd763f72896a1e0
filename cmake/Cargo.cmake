# Cargo.cmake
# -----------
# Builds a Rust staticlib of the workspace with cargo (release profile) as part of the
# CMake build and exposes it as an imported static library target.
#
#   fiberfoam_cargo_staticlib(<target>
#       PACKAGE <cargo package>           e.g. fiberfoam-capi
#       LIBNAME <library name>            e.g. fiberfoam_capi -> libfiberfoam_capi.a
#       WORKSPACE <folder of Cargo.toml>
#       INCLUDE_DIR <folder of the C header>)
#
# cargo runs whenever a Rust source, a Cargo.toml, Cargo.lock or a build script of the
# workspace changes (the file list is re-globbed at build time, so new files count too);
# cargo itself then decides what to recompile.
#
# Instead of building, a prebuilt library can be given with
#   -DFIBERFOAM_CAPI_LIBRARY=/path/libfiberfoam_capi.a
# The Rust standard library of a staticlib needs pthread, dl and m at link time: the
# target carries them.

function(fiberfoam_cargo_staticlib target)
    cmake_parse_arguments(ARG "" "PACKAGE;LIBNAME;WORKSPACE;INCLUDE_DIR" "" ${ARGN})
    foreach(_req PACKAGE LIBNAME WORKSPACE INCLUDE_DIR)
        if(NOT ARG_${_req})
            message(FATAL_ERROR "fiberfoam_cargo_staticlib: ${_req} is required")
        endif()
    endforeach()

    set(FIBERFOAM_CAPI_LIBRARY "" CACHE FILEPATH
        "Prebuilt ${ARG_LIBNAME} static library (empty: build it with cargo)")

    if(FIBERFOAM_CAPI_LIBRARY)
        if(NOT EXISTS "${FIBERFOAM_CAPI_LIBRARY}")
            message(FATAL_ERROR "FIBERFOAM_CAPI_LIBRARY='${FIBERFOAM_CAPI_LIBRARY}' does not exist")
        endif()
        set(_lib "${FIBERFOAM_CAPI_LIBRARY}")
        message(STATUS "Rust library: prebuilt ${_lib}")
        add_custom_target(${target}_cargo)
    else()
        find_program(CARGO_EXECUTABLE cargo
            HINTS "$ENV{CARGO_HOME}/bin" "$ENV{HOME}/.cargo/bin")
        if(NOT CARGO_EXECUTABLE)
            message(FATAL_ERROR
                "cargo not found: install Rust (https://rustup.rs) or put cargo on PATH, "
                "or pass -DFIBERFOAM_CAPI_LIBRARY=<prebuilt lib${ARG_LIBNAME}.a>")
        endif()

        if(DEFINED ENV{CARGO_TARGET_DIR} AND NOT "$ENV{CARGO_TARGET_DIR}" STREQUAL "")
            set(_target_dir "$ENV{CARGO_TARGET_DIR}")
        else()
            set(_target_dir "${ARG_WORKSPACE}/target")
        endif()
        set(_lib "${_target_dir}/release/lib${ARG_LIBNAME}.a")
        message(STATUS "Rust library: ${_lib} (cargo build --release -p ${ARG_PACKAGE})")

        file(GLOB_RECURSE _rust_sources CONFIGURE_DEPENDS
            "${ARG_WORKSPACE}/rust-core/*.rs"
            "${ARG_WORKSPACE}/rust-core/*Cargo.toml"
            "${ARG_WORKSPACE}/rust-core/*.toml")
        set(_deps ${_rust_sources} "${ARG_WORKSPACE}/Cargo.toml")
        if(EXISTS "${ARG_WORKSPACE}/Cargo.lock")
            list(APPEND _deps "${ARG_WORKSPACE}/Cargo.lock")
        endif()

        add_custom_command(
            OUTPUT "${_lib}"
            COMMAND "${CMAKE_COMMAND}" -E echo "cargo build --release -p ${ARG_PACKAGE}"
            COMMAND "${CARGO_EXECUTABLE}" build --release -p ${ARG_PACKAGE}
                    --manifest-path "${ARG_WORKSPACE}/Cargo.toml"
            # cargo leaves the library untouched when nothing changed: touch it so the
            # output is newer than the sources and the rule is not rerun every build.
            COMMAND "${CMAKE_COMMAND}" -E touch_nocreate "${_lib}"
            DEPENDS ${_deps}
            WORKING_DIRECTORY "${ARG_WORKSPACE}"
            COMMENT "Building the Rust library ${ARG_LIBNAME} with cargo"
            VERBATIM)
        add_custom_target(${target}_cargo DEPENDS "${_lib}")
    endif()

    add_library(${target} STATIC IMPORTED GLOBAL)
    set_target_properties(${target} PROPERTIES
        IMPORTED_LOCATION "${_lib}"
        INTERFACE_INCLUDE_DIRECTORIES "${ARG_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "pthread;dl;m")
    add_dependencies(${target} ${target}_cargo)
endfunction()
