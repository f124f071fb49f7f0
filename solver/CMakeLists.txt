# The physics and numerics of the ring model: no I/O, no printing. The public headers are
# include/ringtire/*.h (installed as <ringtire/NAME.h>); the .cc files and the headers beside them
# are internal.
add_library(ringtire_solver STATIC
  contact.cc
  direct.cc
  estimate.cc
  frf_functions.cc
  modes.cc
  params.cc
  params_toml.cc
  presets.cc
  ring_coefficients.cc
  sparse_lu.cc
  synthesis.cc
  transfer.cc)
target_include_directories(ringtire_solver
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  # the internal headers (solver/ring_coefficients.h, ...) of the other layers and the tests
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(ringtire_solver PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
# `#pragma omp simd` reductions in the n-series loops (no OpenMP runtime needed)
target_compile_options(ringtire_solver PRIVATE -fopenmp-simd)

# The direct solver (solver/direct*.cc) factorizes its sparse systems with UMFPACK.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
find_package(SuiteSparse REQUIRED)
target_link_libraries(ringtire_solver PRIVATE SuiteSparse::UMFPACK)
