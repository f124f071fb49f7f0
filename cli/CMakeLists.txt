# The ringtire executable: a thin layer over the libraries. Each subcommand lives in its own
# cmd_*.cc and registers itself (see command.h), so adding a command touches only this list.
# The value parsers (parsers.cc) are a library of their own: the fuzz harnesses link them.
add_library(ringtire_cli_parsers STATIC parsers.cc measured_frf.cc)
# measured_frf.cc fills the MeasuredFrf of <ringtire/fit.h> (a plain struct): the header only, not
# the Ceres-linked library, so the fuzz harnesses stay free of Ceres.
target_include_directories(ringtire_cli_parsers PUBLIC ${CMAKE_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/fit/include)
target_link_libraries(ringtire_cli_parsers PUBLIC ringtire_solver ringtire_sweeps)

# The cleat command's HDF5 file and figure (cleat_output.h): a library of its own, which the tests
# link to lint the figure and read the file's layout.
add_library(ringtire_cli_cleat_output STATIC cleat_output.cc)
target_include_directories(ringtire_cli_cleat_output PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ringtire_cli_cleat_output PUBLIC ringtire_reports ringtire_sweeps
  ringtire_solver nlohmann_json::nlohmann_json)

add_executable(ringtire
  main.cc
  common.cc
  cleat_write.cc
  cmd_analyze.cc
  cmd_bench.cc
  cmd_cleat.cc
  cmd_contact.cc
  cmd_estimate.cc
  cmd_fit.cc
  cmd_frf.cc
  cmd_modes.cc
  cmd_rigid_ring.cc
  cmd_report.cc
  cmd_report_diff.cc
  cmd_sweep.cc
  cmd_sweep_cluster.cc
  cmd_sweep_merge.cc
  cmd_tire_report.cc
  cmd_uff_read.cc
  cmd_version.cc
  mpi_run.cc)
add_dependencies(ringtire ringtire_version)
if(RINGTIRE_MPI)
  set_source_files_properties(mpi_run.cc PROPERTIES COMPILE_DEFINITIONS RINGTIRE_WITH_MPI)
  target_link_libraries(ringtire PRIVATE MPI::MPI_CXX)
endif()
target_include_directories(ringtire PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ringtire PRIVATE ringtire_cli_parsers ringtire_cli_cleat_output
  ringtire_reports ringtire_sweeps ringtire_fit ringtire_solver Boost::program_options
  nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# `ringtire bench` runs the NumPy baseline of the source tree.
target_compile_definitions(ringtire PRIVATE RINGTIRE_BENCH_DIR="${CMAKE_SOURCE_DIR}/bench")
install(TARGETS ringtire RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
