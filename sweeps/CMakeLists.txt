# Parallel evaluation of solver quantities over grids and designs, HDF5/CSV output.
file(GLOB RINGTIRE_SWEEPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(HDF5 REQUIRED COMPONENTS CXX)
add_library(ringtire_sweeps STATIC ${RINGTIRE_SWEEPS_SOURCES})
target_include_directories(ringtire_sweeps PUBLIC ${CMAKE_SOURCE_DIR})
# HDF5 is an implementation detail of sweeps/output.cc: no public header includes it.
target_include_directories(ringtire_sweeps SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(ringtire_sweeps PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(ringtire_sweeps PUBLIC ringtire_solver OpenMP::OpenMP_CXX ${HDF5_LIBRARIES})
