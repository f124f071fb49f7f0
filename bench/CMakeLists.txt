# Benchmarks: built with the project, never run by ctest. Each prints its figures as ratios to a
# baseline measured in the same run.
add_executable(frf_bench frf_bench.cc)
target_link_libraries(frf_bench PRIVATE ringtire_solver)
add_executable(direct_bench direct_bench.cc)
target_link_libraries(direct_bench PRIVATE ringtire_solver)
add_executable(lu_bench lu_bench.cc)
target_link_libraries(lu_bench PRIVATE ringtire_solver)
