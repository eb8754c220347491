# Benchmarks: built by default, run on demand (tools/bench/run_benchmarks.sh).

# The baselines of issue 7: OMPL's RRT-Connect (Debian libompl-dev) and a grid flood fill, with a
# floating-point collision test of their own (checked against the exact one by
# tests/bench/pose_checker_test.cpp).
add_library(cagecheck_baselines STATIC pose_checker.cpp grid_baseline.cpp baseline_scenes.cpp)
target_compile_options(cagecheck_baselines PRIVATE -Wall -Wextra)
target_include_directories(cagecheck_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cagecheck_baselines PUBLIC cagecheck::cagecheck)
add_executable(verify_bench verify_bench.cpp)
target_compile_options(verify_bench PRIVATE -Wall -Wextra)
target_link_libraries(verify_bench PRIVATE cagecheck_baselines CLI11::CLI11)
add_executable(decisiveness_bench decisiveness_bench.cpp)
target_compile_options(decisiveness_bench PRIVATE -Wall -Wextra)
target_link_libraries(decisiveness_bench PRIVATE cagecheck::cagecheck CLI11::CLI11)
if(CAGECHECK_JEMALLOC)
  target_link_libraries(verify_bench PRIVATE ${CAGECHECK_JEMALLOC})
  target_link_libraries(decisiveness_bench PRIVATE ${CAGECHECK_JEMALLOC})
endif()

# OMPL by its library and headers: omplConfig.cmake of Debian 12 lists Boost libraries
# (filesystem, serialization) whose -dev packages libompl-dev does not pull in, and we use none
# of them directly (libompl.so brings its own runtime dependencies).
find_library(CAGECHECK_OMPL ompl)
find_path(CAGECHECK_OMPL_INCLUDE ompl/geometric/SimpleSetup.h PATH_SUFFIXES ompl-1.5 ompl)
find_path(CAGECHECK_EIGEN_INCLUDE Eigen/Core PATH_SUFFIXES eigen3)
if(CAGECHECK_OMPL AND CAGECHECK_OMPL_INCLUDE AND CAGECHECK_EIGEN_INCLUDE)
  # RRT-Connect and its paths as exact witnesses (rrt_witness.hpp), shared with the tests.
  add_library(cagecheck_rrt STATIC rrt_baseline.cpp rrt_witness.cpp)
  target_compile_options(cagecheck_rrt PRIVATE -Wall -Wextra)
  target_include_directories(cagecheck_rrt SYSTEM PRIVATE ${CAGECHECK_OMPL_INCLUDE} ${CAGECHECK_EIGEN_INCLUDE})
  target_link_libraries(cagecheck_rrt PUBLIC cagecheck_baselines ${CAGECHECK_OMPL})
  add_executable(baselines_bench baselines_bench.cpp)
  target_compile_options(baselines_bench PRIVATE -Wall -Wextra)
  target_link_libraries(baselines_bench PRIVATE cagecheck_rrt CLI11::CLI11)
  if(CAGECHECK_JEMALLOC)
    target_link_libraries(baselines_bench PRIVATE ${CAGECHECK_JEMALLOC})
  endif()
else()
  message(STATUS "OMPL not found (Debian: libompl-dev): the RRT-Connect baseline is not built")
endif()
add_executable(time_limit_bench time_limit_bench.cpp)
target_compile_options(time_limit_bench PRIVATE -Wall -Wextra)
target_link_libraries(time_limit_bench PRIVATE cagecheck_baselines CLI11::CLI11)
if(CAGECHECK_JEMALLOC)
  target_link_libraries(time_limit_bench PRIVATE ${CAGECHECK_JEMALLOC})
endif()
add_executable(scaling_bench scaling_bench.cpp)
target_compile_options(scaling_bench PRIVATE -Wall -Wextra)
target_link_libraries(scaling_bench PRIVATE cagecheck_baselines CLI11::CLI11)
if(CAGECHECK_JEMALLOC)
  target_link_libraries(scaling_bench PRIVATE ${CAGECHECK_JEMALLOC})
endif()
