# The scene-reader fuzzer, a project of its own because it needs clang (libFuzzer) and only the
# reader's sources, not the CGAL-heavy library:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
# tools/fuzz.sh builds it and runs it for a bounded time on a seed corpus made from data/.
cmake_minimum_required(VERSION 3.25)
project(cagecheck_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzer needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(yaml-cpp REQUIRED)
find_library(FUZZ_GMPXX gmpxx REQUIRED)
find_library(FUZZ_GMP gmp REQUIRED)
find_library(FUZZ_MPFR mpfr REQUIRED)
set(lib ${CMAKE_CURRENT_SOURCE_DIR}/../../lib)
add_executable(scene_parser_fuzz scene_parser_fuzz.cpp
  ${lib}/src/io/scene_file.cpp ${lib}/src/geometry/rational.cpp ${lib}/src/geometry/ring_geometry.cpp
  ${lib}/src/scene/supported_range.cpp ${lib}/src/io/text_file.cpp
  ${lib}/src/io/json_syntax.cpp ${lib}/src/io/nearest_name.cpp ${lib}/src/io/file_kind.cpp
  ${lib}/src/io/svg_path.cpp ${lib}/src/geometry/curve_enclosure.cpp
  ${lib}/src/geometry/elliptical_arc.cpp ${lib}/src/geometry/rational_interval.cpp
  ${lib}/src/geometry/rotation.cpp)
target_include_directories(scene_parser_fuzz PRIVATE ${lib}/include ${lib}/src)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(scene_parser_fuzz PRIVATE -O1 -g ${sanitizers})
target_link_options(scene_parser_fuzz PRIVATE ${sanitizers})
target_link_libraries(scene_parser_fuzz PRIVATE yaml-cpp ${FUZZ_GMPXX} ${FUZZ_MPFR} ${FUZZ_GMP})
