# Parameters from measured FRFs (fit.h), with Ceres Solver. A library of its own, not part of
# libringtire.so and not installed: the installed package and every consumer of ringtire_solver
# stay free of Ceres (and of its glog, gflags, CHOLMOD, BLAS); only the CLI and its tests link it.
find_package(Ceres 2.1 REQUIRED)
add_library(ringtire_fit STATIC fit.cc)
target_include_directories(ringtire_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ringtire_fit PUBLIC ringtire_solver PRIVATE Ceres::ceres)
