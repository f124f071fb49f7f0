# Parallel evaluation of solver quantities over grids and designs, HDF5/CSV output. The public
# headers are include/ringtire/sweep.h and include/ringtire/sweep/*.h.
find_package(HDF5 REQUIRED COMPONENTS CXX)
add_library(ringtire_sweeps STATIC
  analysis.cc
  build.cc
  design.cc
  engine.cc
  files.cc
  memory.cc
  output.cc
  output_uff.cc
  peaks.cc
  quantity.cc
  quantity_contact.cc
  quantity_frf.cc
  quantity_modes.cc
  quantity_patch.cc
  road_psd.cc
  sensitivity.cc
  sequences.cc
  spec.cc
  table.cc
  uff58.cc)
target_include_directories(ringtire_sweeps PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# HDF5 is an implementation detail of sweeps/output.cc: no public header includes it.
target_include_directories(ringtire_sweeps SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(ringtire_sweeps PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(ringtire_sweeps PUBLIC ringtire_solver OpenMP::OpenMP_CXX
  PRIVATE ${HDF5_LIBRARIES} tomlplusplus::tomlplusplus Boost::headers)
