# Fuzz harnesses of the input parsers: one tests/fuzz/NAME.cc per target of the list below, each defining
# LLVMFuzzerTestOneInput. Two ways to build them:
#
#   RINGTIRE_FUZZ=ON (Clang; scripts/fuzz.sh): the libFuzzer executables fuzz_NAME, every library
#     instrumented (top-level CMakeLists.txt), built by the target `fuzzers`;
#   any other build with testing: fuzz_NAME_replay, the harness with replay_main.cc, which ctest
#     (label fuzz-replay) runs over the seeds corpus/fuzz_NAME/ and the kept findings
#     regressions/fuzz_NAME/, so that every found input stays a regression test.
set(RINGTIRE_FUZZ_TARGETS
  fuzz_freq_grid
  fuzz_measured
  fuzz_measured_frf
  fuzz_params_toml
  fuzz_report_diff_csv
  fuzz_sweep_merge
  fuzz_sweep_spec
)
# A folder of found inputs appears with the first finding of a target: globbed so that ctest
# picks it up without an edit here.
file(GLOB RINGTIRE_FUZZ_REGRESSION_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
# Seeds that live elsewhere in the tree (scripts/fuzz.sh copies them into the working corpus).
set(RINGTIRE_FUZZ_EXTRA_SEEDS_fuzz_sweep_spec ${CMAKE_SOURCE_DIR}/sweeps/examples)

find_package(HDF5 REQUIRED COMPONENTS CXX)

set(RINGTIRE_FUZZ_HARNESSES "")
foreach(name ${RINGTIRE_FUZZ_TARGETS})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  if(RINGTIRE_FUZZ)
    set(exe ${name})
    add_executable(${exe} ${src})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    list(APPEND RINGTIRE_FUZZ_HARNESSES ${exe})
  elseif(BUILD_TESTING)
    set(exe ${name}_replay)
    add_executable(${exe} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
    set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${RINGTIRE_FUZZ_EXTRA_SEEDS_${name}})
    if(${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} IN_LIST RINGTIRE_FUZZ_REGRESSION_DIRS)
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME ${exe} COMMAND ${exe} ${dirs})
    set_tests_properties(${exe} PROPERTIES LABELS fuzz-replay TIMEOUT 300)
  else()
    continue()
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_SOURCE_DIR})
  target_include_directories(${exe} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(${exe} PRIVATE ${HDF5_DEFINITIONS})
  target_link_libraries(${exe} PRIVATE ringtire_cli_parsers ringtire_reports ringtire_sweeps
    ringtire_solver ${HDF5_LIBRARIES} tomlplusplus::tomlplusplus)
endforeach()

if(RINGTIRE_FUZZ)
  add_custom_target(fuzzers DEPENDS ${RINGTIRE_FUZZ_HARNESSES})
endif()
