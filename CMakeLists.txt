cmake_minimum_required(VERSION 3.25)
project(cagecheck VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact verification of object closure (caging) by disc robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CAGECHECK_IS_TOP_LEVEL ON)
else()
  set(CAGECHECK_IS_TOP_LEVEL OFF)
endif()

option(CAGECHECK_BUILD_TESTS "Build the Catch2 test suite" ${CAGECHECK_IS_TOP_LEVEL})
option(CAGECHECK_BUILD_TOOLS "Build the cagecheck CLI and benchmarks" ${CAGECHECK_IS_TOP_LEVEL})
option(CAGECHECK_BUILD_BENCH "Build the benchmark programs (tools/bench)" ${CAGECHECK_BUILD_TOOLS})
option(CAGECHECK_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Not under the sanitizers: Debian's python3 cannot load a module built with them.
if(CAGECHECK_IS_TOP_LEVEL AND NOT CAGECHECK_SANITIZE)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(CAGECHECK_BUILD_PYTHON "Build the Python package (pybind11; docs/python.md)" ${python_default})

if(CAGECHECK_SANITIZE)
  # Every undefined behaviour stops the test that meets it; frame pointers for readable reports.
  # Not the vptr check: CGAL 5.5's arrangement iterators cast DCEL records to their derived type
  # (Arrangement_2_iterators.h:293), which it reports on every arrangement, outside our code.
  # GCC 12's -Wmaybe-uninitialized misfires on std::function under the sanitizers.
  set(sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all)
  add_compile_options(${sanitizers} -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  add_link_options(${sanitizers})
endif()

find_program(CAGECHECK_CCACHE ccache)
if(CAGECHECK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CAGECHECK_CCACHE})
endif()

# CGAL's own CMake would otherwise force a build type; we leave it to the caller.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

include(GNUInstallDirs)
add_subdirectory(lib)
if(CAGECHECK_BUILD_PYTHON)
  # Debian's own interpreter: its packages (python3-pybind11, python3-numpy, ...) are not seen by
  # another python3 that may come first on PATH.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found: the Python package is not built (tools/setup.sh installs it)")
  endif()
endif()
if(CAGECHECK_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(tools)
endif()
if(CAGECHECK_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  find_package(rapidcheck REQUIRED)  # librapidcheck-dev; its config imports only "None" (CGAL-NOTES 8)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cpack -G DEB` in the build directory: one Debian package with the CLI, the library, its
# headers, CMake package and pkg-config file (docs/library.md; tested by tests/install/package_test.sh).
set(CPACK_PACKAGE_NAME cagecheck)
set(CPACK_PACKAGE_VENDOR "cagecheck")
set(CPACK_PACKAGE_CONTACT "cagecheck maintainers <cagecheck@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The run-time libraries from what the binaries link (dpkg-shlibdeps); what the library's users
# compile against besides.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libpng16 loads zlib; named too, so that every library the binary loads has its package here
# (tests/install/package_test.sh). dpkg-shlibdeps appends the rest.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "zlib1g")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libcgal-dev (>= 5.5), libgmp-dev, libmpfr-dev, libyaml-cpp-dev, libpugixml-dev, libpng-dev, pkg-config, python3, python3-numpy")
include(CPack)
