include(Catch)
# One test file per module, in the library's rooms (tests/<room>/<module>_test.cpp); shared
# helpers in tests/support/.
add_executable(cagecheck_tests
  support/main_test.cpp
  geometry/rational_test.cpp
  geometry/double_interval_test.cpp
  geometry/ring_geometry_test.cpp
  geometry/filtered_predicates_test.cpp
  geometry/convex_pieces_test.cpp
  geometry/triangulate_test.cpp
  geometry/eroded_polygon_test.cpp
  geometry/rotation_core_test.cpp
  geometry/half_plane_polygon_test.cpp
  geometry/curved_region_test.cpp
  geometry/elliptical_arc_test.cpp
  geometry/pixel_region_test.cpp
  scene/generate_test.cpp
  scene/supported_range_test.cpp
  io/scene_file_test.cpp
  io/svg_path_test.cpp
  io/svg_drawing_test.cpp
  slice/free_slice_test.cpp
  slice/slice_area_test.cpp
  slice/window_clip_test.cpp
  slice/rounded_shape_test.cpp
  slice/model_containment_test.cpp
  slice/hole_ring_test.cpp
  slice/slice_builder_test.cpp
  slice/cover_arrangement_test.cpp
  slice/piece_union_test.cpp
  slice/swept_inside_test.cpp
  slice/deadline_test.cpp
  closure/verify_test.cpp
  closure/hull_links_test.cpp
  closure/proof_inconsistency_test.cpp
  closure/settled_slices_test.cpp
  closure/forked_links_test.cpp
  closure/escape_planner_test.cpp
  closure/symmetry_test.cpp
  closure/verify_properties_test.cpp
  closure/bounds_test.cpp
  closure/start_arcs_test.cpp
  closure/earlier_escape_test.cpp
  closure/curved_verify_test.cpp
  witness/witness_validator_test.cpp
  witness/contact_turn_test.cpp
  witness/placed_boxes_test.cpp
  witness/witness_end_test.cpp
  decentral/decentralized_test.cpp
  decentral/crosscheck_test.cpp
  quality/robustness_margin_test.cpp
  quality/margin_properties_test.cpp
  quality/escape_energy_test.cpp
  quality/caging_region_test.cpp
  render/render_test.cpp
  render/quality_pictures_test.cpp
  sim/simulate_test.cpp
  sim/interval_check_test.cpp
  cli/progress_line_test.cpp ../tools/cagecheck/progress_line.cpp
)
target_include_directories(cagecheck_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
# The baselines' collision test (tools/bench) is checked against the exact one when it is built.
if(TARGET cagecheck_baselines)
  target_sources(cagecheck_tests PRIVATE bench/pose_checker_test.cpp)
  target_link_libraries(cagecheck_tests PRIVATE cagecheck_baselines)
endif()
# RRT-Connect's witnesses against verify's cages (issue 18), when OMPL is there.
if(TARGET cagecheck_rrt)
  target_sources(cagecheck_tests PRIVATE closure/rrt_witness_test.cpp quality/energy_rrt_test.cpp)
  target_link_libraries(cagecheck_tests PRIVATE cagecheck_rrt)
endif()
target_compile_options(cagecheck_tests PRIVATE -Wall -Wextra)
target_compile_definitions(cagecheck_tests PRIVATE CAGECHECK_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# cagecheck_internal: the tests reach the library's rooms ("slice/cover_arrangement.hpp"), with
# the library's CGAL configuration.
target_link_libraries(cagecheck_tests PRIVATE cagecheck_internal Catch2::Catch2 rapidcheck)
# One ctest entry per test case, except those tagged [slow] (bigger inputs on code paths the
# others cover too), which run together as one entry labelled `slow`: the sanitizer run
# (tools/sanitize.sh) leaves that label out.
catch_discover_tests(cagecheck_tests TEST_SPEC "~[slow]")
add_test(NAME slow_unit_tests COMMAND cagecheck_tests "[slow]")
set_tests_properties(slow_unit_tests PROPERTIES LABELS slow)

if(TARGET cagecheck_cli)
  add_test(NAME cli_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME batch_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME new_user_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/new_user_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME new_user_again_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/new_user_again_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME region_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/region_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME regression_corpus
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/regression_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME determinism
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME simulation_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_cli_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  add_test(NAME render_end_to_end
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_test.sh $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  # The installed library and the Debian package, as their users meet them (docs/library.md).
  # Not under the sanitizers: a user's program is not built with them.
  if(NOT CAGECHECK_SANITIZE)
    add_test(NAME install_and_consume
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR}/data)
    add_test(NAME debian_package
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR}/data)
    # The quick start's configuration compiles with this build's flags (issue 36, item 6).
    add_test(NAME quickstart_same_flags
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/same_flags_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    # Both install the build tree (install_manifest.txt is the build directory's).
    set_tests_properties(install_and_consume debian_package PROPERTIES RESOURCE_LOCK build_tree_install)
  endif()
  # Debian's own interpreter: its packages (python3-*) are not seen by another python3 that may
  # come first on PATH.
  find_program(CAGECHECK_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT CAGECHECK_PYTHON)
    find_program(CAGECHECK_PYTHON python3 REQUIRED)
  endif()
  # The code as the repository's .clang-format says (tools/format.sh).
  add_test(NAME formatting COMMAND bash ${PROJECT_SOURCE_DIR}/tools/format.sh --check)
  # No room of the library includes a room above it (docs/architecture.md).
  add_test(NAME room_arrows COMMAND ${CAGECHECK_PYTHON} ${PROJECT_SOURCE_DIR}/tools/room_arrows.py)
  # Every function of lib/ and tools/cagecheck/ under 80 lines (docs/architecture.md).
  add_test(NAME function_lengths COMMAND ${CAGECHECK_PYTHON} ${PROJECT_SOURCE_DIR}/tools/function_lengths.py)
  # Every command output quoted in README.md and docs/ is what the current build prints.
  add_test(NAME doc_quotes
           COMMAND ${CAGECHECK_PYTHON} ${PROJECT_SOURCE_DIR}/tools/doc_quotes.py --check
                   --cli $<TARGET_FILE:cagecheck_cli>)
  # Skipped (exit 77) with a message when Chromium or ChromeDriver is missing.
  add_test(NAME browser_report
           COMMAND ${CAGECHECK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render/browser_test.py $<TARGET_FILE:cagecheck_cli>
                   ${PROJECT_SOURCE_DIR}/data)
  set_tests_properties(browser_report PROPERTIES SKIP_RETURN_CODE 77)
  # The Python package (docs/python.md) against the CLI, with Debian's pytest and numpy.
  if(TARGET cagecheck_python)
    add_test(NAME python_package
             COMMAND ${CAGECHECK_PYTHON} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_package PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CAGECHECK_CLI=$<TARGET_FILE:cagecheck_cli>")
  endif()
  # Pictures repeat paths the [render] unit tests cover, on inputs much slower under sanitizers.
  set_tests_properties(regression_corpus determinism render_end_to_end doc_quotes PROPERTIES LABELS slow)
endif()
