# A project of a library user: it knows cagecheck only as an installed package (built by
# tests/install/install_test.sh against `cmake --install`'s tree, never against the source tree).
cmake_minimum_required(VERSION 3.25)
project(cagecheck_consumer LANGUAGES CXX)
# The version asked for: 0.1 by default; the install test asks for others too.
set(CAGECHECK_WANTED_VERSION 0.1 CACHE STRING "cagecheck version to ask find_package for")
find_package(cagecheck ${CAGECHECK_WANTED_VERSION} CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE cagecheck::cagecheck)
