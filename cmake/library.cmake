# The library for other programs: libringtire.so (the objects of the solver and sweep archives), the public
# headers <ringtire/NAME.h>, and the CMake package that exports them as ringtire::ringtire:
#
#   find_package(ringtire 0.1 REQUIRED)
#   target_link_libraries(my_program PRIVATE ringtire::ringtire)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(ringtire_library SHARED
  $<TARGET_OBJECTS:ringtire_solver> $<TARGET_OBJECTS:ringtire_sweeps>)
add_library(ringtire::ringtire ALIAS ringtire_library)
set_target_properties(ringtire_library PROPERTIES
  OUTPUT_NAME ringtire
  EXPORT_NAME ringtire
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_dependencies(ringtire_library ringtire_version)
# The archives' own dependencies (UMFPACK, HDF5, toml++, OpenMP); every symbol of the archives is
# already in the objects above, so nothing of the archives themselves is linked twice.
target_link_libraries(ringtire_library PRIVATE ringtire_sweeps PUBLIC Eigen3::Eigen)
target_include_directories(ringtire_library PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/solver/include>
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/sweeps/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ringtire_library PUBLIC cxx_std_20)

install(TARGETS ringtire_library EXPORT ringtireTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/solver/include/ ${CMAKE_SOURCE_DIR}/sweeps/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/generated/ringtire/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ringtire)
set(RINGTIRE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ringtire)
install(EXPORT ringtireTargets NAMESPACE ringtire:: DESTINATION ${RINGTIRE_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/ringtireConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ringtireConfig.cmake INSTALL_DESTINATION ${RINGTIRE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ringtireConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ringtireConfig.cmake ${CMAKE_BINARY_DIR}/ringtireConfigVersion.cmake
  DESTINATION ${RINGTIRE_CMAKE_DIR})
