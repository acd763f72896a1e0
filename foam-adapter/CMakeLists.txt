# Builds libfiberFoam.so, the OpenFOAM function-object library of fiberfoam (type
# `fiberCloud`), against OpenFOAM (see ../cmake/FindOpenFOAM.cmake) and the Rust core's
# C ABI (staticlib built by cargo, see ../cmake/Cargo.cmake); and uncoupledFiberFoam,
# the frozen-flow tracker (applications/uncoupledFiberFoam), against OpenFOAM alone.
#
#   source tools/foam-env.sh
#   cmake -S foam-adapter -B build && cmake --build build
#
# or simply tools/build-adapter.sh.
cmake_minimum_required(VERSION 3.16)
project(fiberFoam LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/../cmake")
get_filename_component(FIBERFOAM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# OpenFOAM's libraries are built with -std=c++11: match it.
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(OpenFOAM REQUIRED)
message(STATUS "OpenFOAM ${OpenFOAM_API}: headers ${OpenFOAM_SRC}, libraries ${OpenFOAM_LIBBIN}")

include(Cargo)
fiberfoam_cargo_staticlib(fiberfoam_capi
    PACKAGE fiberfoam-capi
    LIBNAME fiberfoam_capi
    WORKSPACE "${FIBERFOAM_ROOT}"
    INCLUDE_DIR "${FIBERFOAM_ROOT}/rust-core/capi/include")

# The sources by concern, one folder each (README.md); headers are included by
# their bare names, OpenFOAM's way, from these folders
set(FIBERFOAM_SOURCE_DIRS src src/core src/dictionary src/sampling src/parallel src/output src/boundary src/injection src/coupling src/fvOptions)
set(FIBERFOAM_SOURCES
    src/fiberCloudFunctionObject.C
    src/FiberCoupling.C
    src/FiberCouplingLog.C
    src/FiberCouplingRestart.C
    src/FiberCouplingSegments.C
    src/FiberCouplingTwoWay.C
    src/FiberCouplingWalls.C
    src/FiberCouplingContacts.C
    src/FiberCouplingDispersion.C
    src/coupling/CellPointSpreading.C
    src/coupling/FiberForceDeposit.C
    src/fvOptions/fiberForceSource.C
    src/core/CoreCloud.C
    src/parallel/FiberOwnership.C
    src/parallel/ContactClusters.C
    src/dictionary/FiberDictionary.C
    src/dictionary/FiberDictionaryFibers.C
    src/dictionary/FiberDictionaryContacts.C
    src/dictionary/FiberSchema.C
    src/dictionary/DictionaryReading.C
    src/sampling/FlowSampler.C
    src/sampling/FlowSamplerLocate.C
    src/sampling/CellPointInterpolation.C
    src/sampling/LocalCellPointInterpolation.C
    src/sampling/PointValueRule.C
    src/sampling/PeriodicImages.C
    src/sampling/TurbulentDispersion.C
    src/sampling/CellSearch.C
    src/parallel/SegmentExchange.C
    src/parallel/SegmentStateTransfer.C
    src/parallel/ProcessorLists.C
    src/parallel/SegmentRoutes.C
    src/output/FiberCloudWriter.C
    src/output/CloudRestart.C
    src/output/FiberFields.C
    src/boundary/ExitPatches.C
    src/boundary/BoundaryFaceSearch.C
    src/boundary/PatchInteraction.C
    src/boundary/WallContacts.C
    src/output/FiberFieldAverage.C
    src/injection/FiberInjection.C
    src/injection/FiberInjectionRestart.C
    src/injection/InjectionSite.C
    src/injection/SizeDistribution.C
    src/injection/FiberFit.C)
add_library(fiberFoam SHARED ${FIBERFOAM_SOURCES})
set_source_files_properties(${FIBERFOAM_SOURCES} PROPERTIES LANGUAGE CXX)

target_include_directories(fiberFoam PRIVATE ${FIBERFOAM_SOURCE_DIRS})
target_compile_options(fiberFoam PRIVATE -Wall -Wextra)
target_link_libraries(fiberFoam PRIVATE
    OpenFOAM::lagrangian OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM
    fiberfoam_capi)
# The Rust library's symbols stay inside libfiberFoam.so: no clash with other libraries.
target_link_options(fiberFoam PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(fiberFoam PROPERTIES OUTPUT_NAME fiberFoam PREFIX lib)

add_custom_command(TARGET fiberFoam POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -DLIBRARY=$<TARGET_FILE:fiberFoam>
            "-DSEARCH_DIRS=${OpenFOAM_LIBBIN}"
            -P "${FIBERFOAM_ROOT}/cmake/CheckUndefinedSymbols.cmake"
    COMMENT "Checking libfiberFoam.so for undefined symbols"
    VERBATIM)

install(TARGETS fiberFoam LIBRARY DESTINATION lib)

# uncoupledFiberFoam, the frozen-flow tracker (applications/uncoupledFiberFoam):
# an OpenFOAM application that loads the function object through the case's
# libs entry, as any solver does, so it links OpenFOAM's libraries only (the
# reason is in its header); it shares one header with the library
# (src/UncoupledRun.H). Built into the build folder beside libfiberFoam.so.
set(UNCOUPLED_SOURCES applications/uncoupledFiberFoam/uncoupledFiberFoam.C)
add_executable(uncoupledFiberFoam ${UNCOUPLED_SOURCES})
set_source_files_properties(${UNCOUPLED_SOURCES} PROPERTIES LANGUAGE CXX)
target_include_directories(uncoupledFiberFoam PRIVATE
    applications/uncoupledFiberFoam src)
target_compile_options(uncoupledFiberFoam PRIVATE -Wall -Wextra)
target_link_libraries(uncoupledFiberFoam PRIVATE
    OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
# As wmake links OpenFOAM's applications (linux64Gcc c++ rules): libPstream, the
# MPI layer, comes with libOpenFOAM (it chooses the MPI at run time)
target_link_options(uncoupledFiberFoam PRIVATE
    "LINKER:--add-needed" "LINKER:--no-as-needed")

install(TARGETS uncoupledFiberFoam RUNTIME DESTINATION bin)
