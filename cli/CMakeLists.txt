# The ringtire executable: a thin layer over the libraries. Each subcommand lives in its own
# cmd_*.cc and registers itself (see command.h), so adding a command touches no shared file.
file(GLOB RINGTIRE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(ringtire ${RINGTIRE_CLI_SOURCES})
add_dependencies(ringtire ringtire_version)
target_include_directories(ringtire PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ringtire PRIVATE ringtire_reports ringtire_sweeps ringtire_solver
  Boost::program_options nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
