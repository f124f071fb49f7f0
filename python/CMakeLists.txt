# The Python module `import ringtire` (pybind11, Debian's pybind11-dev): python/ringtire/ is the
# package, python/module.cc its C++ part ringtire._ringtire, linked with the static archives so
# that the module needs no libringtire.so at run time. The build tree's python/ folder is an
# importable package folder (PYTHONPATH=build/python); `cmake --install` puts the package into
# Python's site-packages of the install prefix.
# Debian's interpreter, where python3-numpy, python3-pytest and python3-h5py install (a python3
# earlier in PATH may have none of them); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

# NO_EXTRAS: no link-time optimization and stripping (the archives are not LTO objects).
pybind11_add_module(ringtire_python NO_EXTRAS module.cc)
set_target_properties(ringtire_python PROPERTIES
  OUTPUT_NAME _ringtire
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ringtire)
add_dependencies(ringtire_python ringtire_version)
target_include_directories(ringtire_python PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(ringtire_python PRIVATE ringtire_sweeps ringtire_solver)
# -Wpedantic and -Wextra stay on; pybind11's own headers are system headers (no warnings).

# The pure-Python part, copied beside the module whenever it changes.
set(RINGTIRE_PYTHON_FILES ringtire/__init__.py)
set(ringtire_python_copies "")
foreach(f ${RINGTIRE_PYTHON_FILES})
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND ringtire_python_copies ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
add_custom_target(ringtire_python_files ALL DEPENDS ${ringtire_python_copies})
add_dependencies(ringtire_python ringtire_python_files)

# The package folder of the install prefix that the interpreter searches (Debian, prefix
# /usr/local: lib/python3.11/dist-packages), relative to the prefix so that --prefix moves it,
# unless RINGTIRE_PYTHON_INSTALL_DIR says otherwise.
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/site_dir.py ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE RINGTIRE_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(RINGTIRE_PYTHON_INSTALL_DIR ${RINGTIRE_PYTHON_PLATLIB} CACHE STRING
  "Where `cmake --install` puts the Python package ringtire")
install(TARGETS ringtire_python LIBRARY DESTINATION ${RINGTIRE_PYTHON_INSTALL_DIR}/ringtire)
install(FILES ${RINGTIRE_PYTHON_FILES} DESTINATION ${RINGTIRE_PYTHON_INSTALL_DIR}/ringtire)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
