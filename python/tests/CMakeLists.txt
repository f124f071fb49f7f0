# The Python module's tests (pytest, Debian's python3-pytest), one ctest test per pytest test.
# They import the module from the build tree and run the built ringtire executable.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, h5py"
  RESULT_VARIABLE ringtire_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(ringtire_pytest_missing)
  message(FATAL_ERROR "The Python tests need pytest, NumPy and h5py for ${Python3_EXECUTABLE} "
                      "(Debian: python3-pytest python3-numpy python3-h5py; scripts/install-deps.sh)")
endif()
set(RINGTIRE_PYTEST_NAMES
  test_modes_reproduce_table_3_2
  test_estimate_reproduces_table_8_3
  test_frf_is_bitwise_the_hdf5_file_of_ringtire_sweep
  test_frf_grid_units_and_result
  test_natural_frequencies_are_bitwise_the_sweep_quantity
  test_contact_is_bitwise_the_sweep_quantity
  test_a_failed_point_says_why_and_a_warning_arrives_as_a_note
  test_sweep_spec_errors_have_the_text_of_the_command
  test_parameter_errors_name_the_parameter_unit_and_range
  test_params_builder_applies_preset_then_file_then_overrides
  test_the_sweep_equals_an_independent_numpy_implementation)
foreach(t ${RINGTIRE_PYTEST_NAMES})
  add_test(NAME python.${t}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_ringtire.py -k ${t})
  set_tests_properties(python.${t} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RINGTIRE_EXE=$<TARGET_FILE:ringtire>")
endforeach()
