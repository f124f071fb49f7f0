# Thesis tables, figures and the HTML report.
file(GLOB RINGTIRE_REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ringtire_reports STATIC ${RINGTIRE_REPORTS_SOURCES})
target_include_directories(ringtire_reports PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ringtire_reports PUBLIC ringtire_solver ringtire_sweeps)
