# The installed package, used as somebody else's project would: installs the build into a fresh
# prefix, configures and builds tests/install/consumer with find_package(ringtire), runs it and
# writes what it printed to WORK_DIR/consumer.out (tests/install_test.cc checks the numbers).
# The Python package must be installed under the prefix as well.
#
#   cmake -DBUILD_DIR=build -DSOURCE_DIR=. -DWORK_DIR=/tmp/x -P tests/install/check.cmake
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# Everything lands under the prefix, the Python package too (nothing outside it is touched).
file(GLOB python_package ${prefix}/lib/python3*/*-packages/ringtire/__init__.py)
if(NOT python_package)
  message(FATAL_ERROR "the Python package ringtire is not under ${prefix}/lib/python3.X/")
endif()
# Only the installed files: the consumer sees neither the source tree nor the build tree.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/consumer)

file(WRITE ${WORK_DIR}/consumer.out "${out}")
