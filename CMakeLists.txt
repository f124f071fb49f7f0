cmake_minimum_required(VERSION 3.25)
project(ringtire VERSION 0.1.0 LANGUAGES CXX)

# Flexible-ring model of the in-plane dynamics of tires (S. Gong, "A Study of In-Plane Dynamics of
# Tires", TU Delft, 1993). Layout: solver/ (physics, no I/O), sweeps/ (parallel evaluation),
# reports/ (figures, tables, HTML), cli/ (the ringtire executable), tests/ (GoogleTest).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitizers for every target, compile and link (CMakePresets.json: preset `asan`). Empty, the
# default, adds nothing. Any report aborts the process: no finding is recovered from.
set(RINGTIRE_SANITIZE "" CACHE STRING
  "Sanitizers for every target, a list such as address;undefined;float-cast-overflow (empty: none)")
if(RINGTIRE_SANITIZE)
  list(JOIN RINGTIRE_SANITIZE "," ringtire_sanitizers)
  add_compile_options(-fsanitize=${ringtire_sanitizers} -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${ringtire_sanitizers} -fno-sanitize-recover=all)
  # GCC's manual (Instrumentation Options): "sanitizers tend to increase the rate of false
  # positive warnings, most notably those around -Wmaybe-uninitialized"; GCC 12 gives them in
  # libstdc++'s <regex> (std::function in its NFA states) under -fsanitize=address.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# libFuzzer harnesses of the input parsers (tests/fuzz, scripts/fuzz.sh): Clang only. Every target
# gets the coverage instrumentation and ASan + UBSan; the harnesses link libFuzzer. The UBSan
# checks keep clang from vectorizing the `#pragma omp simd` loops, which it would report as
# -Wpass-failed: a property of the instrumented build, not of the code.
option(RINGTIRE_FUZZ "Build the libFuzzer harnesses of tests/fuzz (Clang)" OFF)
if(RINGTIRE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RINGTIRE_FUZZ needs Clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g -Wno-pass-failed)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
# MPI for `mpirun -n K ringtire sweep` (cli/mpi_run.cc, the only code that calls it): on by default
# when an MPI library is found; without it the build is the same and mpirun is refused.
# Only the C API is called; the C++ bindings (deprecated) are left out. The CXX component, since
# the project compiles no C.
set(MPI_CXX_SKIP_MPICXX TRUE)
if(NOT DEFINED RINGTIRE_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  set(ringtire_mpi_default ${MPI_CXX_FOUND})
else()
  set(ringtire_mpi_default OFF)
endif()
option(RINGTIRE_MPI "Build the MPI path of ringtire sweep (mpirun)" ${ringtire_mpi_default})
if(RINGTIRE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Version and commit for the provenance of every output file, refreshed on every build.
add_custom_target(ringtire_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DINPUT=${CMAKE_SOURCE_DIR}/cmake/version.h.in
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/ringtire/version.h
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/ringtire/version.h
  COMMENT "ringtire version header")

# Static archives (position independent: the shared library and the Python module are made of them).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(solver)
add_subdirectory(sweeps)
add_subdirectory(fit)  # parameters from measured FRFs (Ceres); not in the installed library
include(cmake/library.cmake)  # libringtire.so, <ringtire/*.h>, find_package(ringtire)
add_subdirectory(reports)
add_subdirectory(cli)
add_subdirectory(bench)  # benchmarks: built, never run by ctest

include(CTest)
# import ringtire. Not in the instrumented builds: a sanitizer runtime cannot be loaded into the
# Python interpreter after its start.
if(NOT RINGTIRE_SANITIZE AND NOT RINGTIRE_FUZZ)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(tests/fuzz)  # fuzz harnesses (RINGTIRE_FUZZ) or their replay tests
