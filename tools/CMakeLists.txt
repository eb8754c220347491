add_executable(cagecheck_cli cagecheck/main.cpp cagecheck/output_file.cpp)
set_target_properties(cagecheck_cli PROPERTIES OUTPUT_NAME cagecheck)
target_compile_options(cagecheck_cli PRIVATE -Wall -Wextra)
target_link_libraries(cagecheck_cli PRIVATE cagecheck::cagecheck CLI11::CLI11)
