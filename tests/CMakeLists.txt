# One GoogleTest executable per tests/NAME.cc of this list; ctest discovers the individual tests.
include(GoogleTest)
set(RINGTIRE_TESTS
  analyze_cli_test
  bad_input_catalog_test
  cleat_psd_test
  cleat_modal_test
  cleat_output_test
  cleat_test
  cli_test
  contact_cli_test
  contact_test
  derivatives_test
  direct_convergence_test
  direct_damped_test
  direct_modal_test
  direct_modes_test
  direct_patch_test
  direct_report_test
  direct_solver_test
  estimate_test
  fit_test
  frf_block_test
  frf_direct_cli_test
  hardening_test
  install_test
  modes_test
  mpi_test
  params_test
  report_ch5_test
  report_cli_test
  report_diff_test
  report_figures_test
  report_frf_figures_test
  report_lint_test
  report_patch_figure_test
  report_road_figures_test
  report_tables_test
  rigid_ring_test
  sensitivity_test
  slurm_test
  sweep_contact_test
  sweep_direct_test
  sweep_engine_test
  sweep_h5py_test
  sweep_memory_test
  sweep_report_test
  sweep_mode_shape_test
  sweep_patch_test
  sweep_response_test
  sweep_derivatives_test
  sweep_sequence_design_test
  sweep_spec_test
  sweep_spec_toml_test
  synthesis_test
  table_test
  tire_report_test
  transfer_cli_test
  transfer_test
  uff58_test
)
# The helpers of tests/test_support.h, compiled once for all the test executables.
add_library(ringtire_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cc)
target_include_directories(ringtire_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ringtire_test_support PUBLIC GTest::gtest)
target_compile_definitions(ringtire_test_support PRIVATE
  RINGTIRE_EXE="$<TARGET_FILE:ringtire>"
  RINGTIRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Tests with a main() of their own, built below instead.
set(RINGTIRE_OWN_MAIN_TESTS bad_input_catalog_test)
foreach(name ${RINGTIRE_TESTS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  if(name IN_LIST RINGTIRE_OWN_MAIN_TESTS)
    continue()
  endif()
  # The consumer of the installed package is an ordinary build: it cannot link an instrumented one.
  if(name STREQUAL "install_test" AND (RINGTIRE_SANITIZE OR RINGTIRE_FUZZ))
    continue()
  endif()
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ringtire_test_support ringtire_reports ringtire_sweeps
    ringtire_solver GTest::gtest GTest::gtest_main GTest::gmock OpenMP::OpenMP_CXX
    tomlplusplus::tomlplusplus)
  target_compile_definitions(${name} PRIVATE
    RINGTIRE_EXE="$<TARGET_FILE:ringtire>"
    RINGTIRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RINGTIRE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${name} ringtire)
  if(name STREQUAL "cleat_output_test")
    target_link_libraries(${name} PRIVATE ringtire_cli_cleat_output)  # the figure and HDF5 file
  endif()
  if(name STREQUAL "fit_test")
    target_link_libraries(${name} PRIVATE ringtire_fit ringtire_cli_parsers)  # Ceres: only here
  endif()
  set(labels "")
  if(name STREQUAL "mpi_test")
    # mpirun of the build's MPI; empty without it (the tests then skip, saying why).
    if(RINGTIRE_MPI)
      target_compile_definitions(${name} PRIVATE RINGTIRE_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    else()
      target_compile_definitions(${name} PRIVATE RINGTIRE_TEST_MPIEXEC="")
    endif()
    set(labels LABELS mpi)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ${labels})
endforeach()

# The bad-input catalog: its main() registers one test per case of tests/data/bad_inputs.json,
# and ctest lists the cases afresh at every run (PRE_TEST), so an edited catalog needs no rebuild.
add_executable(bad_input_catalog_test bad_input_catalog_test.cc)
target_include_directories(bad_input_catalog_test PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bad_input_catalog_test PRIVATE GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(bad_input_catalog_test PRIVATE
  RINGTIRE_EXE="$<TARGET_FILE:ringtire>"
  RINGTIRE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(bad_input_catalog_test ringtire)
gtest_discover_tests(bad_input_catalog_test DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)
