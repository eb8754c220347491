# main.cpp dispatches; one file per subcommand (*_command.cpp); the rest is shared by them.
add_executable(cagecheck_cli cagecheck/main.cpp
  cagecheck/option_checks.cpp
  cagecheck/slice_command.cpp cagecheck/verify_command.cpp cagecheck/validate_command.cpp
  cagecheck/decentral_command.cpp cagecheck/generate_command.cpp cagecheck/crosscheck_command.cpp
  cagecheck/render_command.cpp cagecheck/report_command.cpp cagecheck/simulate_command.cpp
  cagecheck/verify_trajectory_command.cpp cagecheck/check_command.cpp cagecheck/import_command.cpp cagecheck/margin_command.cpp
  cagecheck/energy_command.cpp cagecheck/batch_command.cpp cagecheck/region_command.cpp
  cagecheck/enum_options.cpp cagecheck/gravity_option.cpp cagecheck/output_file.cpp cagecheck/search_options.cpp cagecheck/threshold_option.cpp cagecheck/usage_hint.cpp
  cagecheck/exit_codes.cpp cagecheck/batch.cpp cagecheck/progress_line.cpp
  cagecheck/json_lines_file.cpp cagecheck/scene_source.cpp cagecheck/verify_option_set.cpp)
set_target_properties(cagecheck_cli PROPERTIES OUTPUT_NAME cagecheck)
target_compile_options(cagecheck_cli PRIVATE -Wall -Wextra)
# --version says what project() says, nothing written twice.
target_compile_definitions(cagecheck_cli PRIVATE CAGECHECK_VERSION="${PROJECT_VERSION}")
target_link_libraries(cagecheck_cli PRIVATE cagecheck::cagecheck CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS cagecheck_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Arrangements allocate and free many small objects; jemalloc makes verify about 20% faster
# (measured on the hexagon scenes, docs/benchmarks.md). The library itself does not depend on it.
# Not under the sanitizers: AddressSanitizer must own malloc.
find_library(CAGECHECK_JEMALLOC NAMES jemalloc)
if(CAGECHECK_JEMALLOC AND NOT CAGECHECK_SANITIZE)
  target_link_libraries(cagecheck_cli PRIVATE ${CAGECHECK_JEMALLOC})
endif()
if(CAGECHECK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
