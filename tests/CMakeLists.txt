# One GoogleTest executable per tests/*_test.cc; ctest discovers the individual tests.
include(GoogleTest)
file(GLOB RINGTIRE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${RINGTIRE_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cc)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ringtire_reports ringtire_sweeps ringtire_solver
    GTest::gtest GTest::gtest_main GTest::gmock OpenMP::OpenMP_CXX)
  target_compile_definitions(${name} PRIVATE
    RINGTIRE_EXE="$<TARGET_FILE:ringtire>"
    RINGTIRE_SHARED_DIR="${RINGTIRE_SHARED_DIR}"
    RINGTIRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(${name} ringtire)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
