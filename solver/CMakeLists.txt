# The physics and numerics of the ring model: no I/O, no printing.
file(GLOB RINGTIRE_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ringtire_solver STATIC ${RINGTIRE_SOLVER_SOURCES})
target_include_directories(ringtire_solver PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ringtire_solver PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus)
# `#pragma omp simd` reductions in the n-series loops (no OpenMP runtime needed)
target_compile_options(ringtire_solver PRIVATE -fopenmp-simd)

# The direct solver (solver/direct*.cc) factorizes its sparse systems with UMFPACK.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
find_package(SuiteSparse REQUIRED)
target_link_libraries(ringtire_solver PRIVATE SuiteSparse::UMFPACK)
