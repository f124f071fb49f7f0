# Parallel evaluation of solver quantities over grids and designs.
file(GLOB RINGTIRE_SWEEPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(RINGTIRE_SWEEPS_SOURCES)
  add_library(ringtire_sweeps STATIC ${RINGTIRE_SWEEPS_SOURCES})
else()
  add_library(ringtire_sweeps INTERFACE)
endif()
target_include_directories(ringtire_sweeps INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(ringtire_sweeps INTERFACE ringtire_solver OpenMP::OpenMP_CXX)
