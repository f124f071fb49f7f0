# A program of somebody else's that uses the installed ringtire package (tests/install/check.cmake).
cmake_minimum_required(VERSION 3.25)
project(ringtire_consumer LANGUAGES CXX)
find_package(ringtire 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE ringtire::ringtire)
