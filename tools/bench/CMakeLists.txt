# Benchmarks: built by default, run on demand (tools/bench/run_benchmarks.sh).
add_executable(verify_bench verify_bench.cpp)
target_compile_options(verify_bench PRIVATE -Wall -Wextra)
target_link_libraries(verify_bench PRIVATE cagecheck::cagecheck CLI11::CLI11)
add_executable(decisiveness_bench decisiveness_bench.cpp)
target_compile_options(decisiveness_bench PRIVATE -Wall -Wextra)
target_link_libraries(decisiveness_bench PRIVATE cagecheck::cagecheck CLI11::CLI11)
