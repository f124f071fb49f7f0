# Thesis tables, figures and the HTML report.
set(RINGTIRE_REPORTS_SOURCES
  checks.cc
  data_table.cc
  diff.cc
  direct_report.cc
  figure.cc
  figures_ch3.cc
  figures_ch5.cc
  figures_ch6_7.cc
  figures_ch8.cc
  figures_check.cc
  figures_road.cc
  frf_data.cc
  lint.cc
  mode_shapes.cc
  render.cc
  report.cc
  sweep_spec.cc
  tables.cc
  thesis_tables.cc
  sweep_report.cc
  tire_report.cc)

# The templates and docs/errata.md are compiled in (reports/embed.cmake).
file(GLOB_RECURSE RINGTIRE_EMBEDDED_INPUTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/templates/*
  ${CMAKE_SOURCE_DIR}/docs/errata.md)
set(RINGTIRE_EMBEDDED_CC ${CMAKE_BINARY_DIR}/generated/ringtire/embedded_files.cc)
add_custom_command(OUTPUT ${RINGTIRE_EMBEDDED_CC}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DOUT=${RINGTIRE_EMBEDDED_CC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${RINGTIRE_EMBEDDED_INPUTS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the report templates")

# gnuplot-iostream needs Boost.Iostreams and Boost.Filesystem.
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem)
# The figure lint reads the PNGs that gnuplot renders (reports/lint.h).
find_package(PNG REQUIRED)

add_library(ringtire_reports STATIC ${RINGTIRE_REPORTS_SOURCES} ${RINGTIRE_EMBEDDED_CC})
# diff.cc and report.cc include the generated ringtire/version.h.
add_dependencies(ringtire_reports ringtire_version)
target_include_directories(ringtire_reports PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
  PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ringtire_reports PUBLIC ringtire_solver ringtire_sweeps
  PRIVATE Boost::iostreams Boost::filesystem nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PNG::PNG)
