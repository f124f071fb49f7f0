# The physics and numerics of the ring model: no I/O, no printing. The public headers are
# include/ringtire/*.h (installed as <ringtire/NAME.h>); the .cc files and the headers beside them
# are internal.
add_library(ringtire_solver STATIC
  cleat.cc
  cleat_newmark.cc
  contact.cc
  direct.cc
  estimate.cc
  frf_block.cc
  frf_functions.cc
  frf_kernel_avx2.cc
  frf_kernel_avx512.cc
  frf_kernel_generic.cc
  modes.cc
  params.cc
  params_toml.cc
  presets.cc
  rigid_ring.cc
  road.cc
  ring_coefficients.cc
  derivatives_frf.cc
  derivatives_modes.cc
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

# The batched kernel, once per instruction set (solver/frf_kernel.h), chosen at run time: the
# binary stays portable (no -march=native), the wider paths contract a * b + c into fused
# multiply-adds.
set_source_files_properties(frf_kernel_avx2.cc PROPERTIES COMPILE_OPTIONS
  "-mavx2;-mfma;-ffp-contract=fast")
set_source_files_properties(frf_kernel_avx512.cc PROPERTIES COMPILE_OPTIONS
  "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma;-mprefer-vector-width=512;-ffp-contract=fast")

# The direct solver (solver/direct*.cc) factorizes its sparse systems with KLU (UMFPACK: the
# alternative backend of solver/sparse_lu.cc).
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
find_package(SuiteSparse REQUIRED)
target_link_libraries(ringtire_solver PRIVATE SuiteSparse::UMFPACK SuiteSparse::KLU)
