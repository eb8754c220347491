add_library(cagecheck
  src/geometry/rational.cpp
  src/geometry/ring_geometry.cpp
  src/io/scene_file.cpp
  src/io/text_file.cpp
  src/io/json_syntax.cpp
  src/io/nearest_name.cpp
  src/geometry/rotation.cpp
  src/geometry/disc_polygon.cpp
  src/geometry/penetration.cpp
  src/geometry/exact_bounds.cpp
  src/geometry/eroded_triangle.cpp
  src/scene/scene_frame.cpp
  src/scene/supported_range.cpp
  src/geometry/tiling_check.cpp
  src/closure/immobility.cpp
  src/witness/witness_validator.cpp
  src/witness/contact_turn.cpp
  src/witness/witness_end.cpp
  # CGAL-heavy units, one job each so that two of them compile in parallel within memory.
  src/geometry/convex_pieces.cpp
  src/slice/cover_arrangement.cpp
  src/slice/cobstacle.cpp
  src/geometry/rounded_shape.cpp
  src/slice/slice_builder.cpp
  src/slice/window_clip.cpp
  src/slice/free_slice.cpp
  src/closure/escape_path.cpp
  src/closure/certified_verifier.cpp
  src/closure/sampled_verifier.cpp
  src/closure/verify.cpp
  src/decentral/decentralized.cpp
  src/decentral/decentral_preconditions.cpp
  src/closure/turn_plan.cpp
  src/closure/contact_release.cpp
  src/closure/turn_out_of_contact.cpp
  src/closure/float_model.cpp
  src/closure/straight_slide.cpp
  src/sim/potential_fields.cpp
  src/sim/simulate.cpp
  src/io/trajectory_file.cpp
  src/geometry/interval_filter.cpp
  src/scene/generate.cpp
  src/decentral/crosscheck.cpp
  src/io/slice_report.cpp
  src/io/verify_report.cpp
  src/io/witness_file.cpp
  src/io/decentral_report.cpp
  src/render/slice_drawing.cpp
  src/render/svg_canvas.cpp
  src/render/picture_panels.cpp
  src/render/render_svg.cpp
  src/render/html_report.cpp
)
add_library(cagecheck::cagecheck ALIAS cagecheck)
target_include_directories(cagecheck
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(cagecheck PUBLIC cxx_std_20)
target_compile_definitions(cagecheck PRIVATE CGAL_USE_GMPXX=1 CGAL_HAS_NO_THREADS=1)
target_compile_options(cagecheck PRIVATE -Wall -Wextra)
find_library(CAGECHECK_GMPXX gmpxx REQUIRED)
find_library(CAGECHECK_GMP gmp REQUIRED)
find_library(CAGECHECK_MPFR mpfr REQUIRED)
target_link_libraries(cagecheck
  PUBLIC ${CAGECHECK_GMPXX} ${CAGECHECK_GMP}
  PRIVATE CGAL::CGAL ${CAGECHECK_MPFR} yaml-cpp nlohmann_json::nlohmann_json)

# The library's internals (lib/src/<room>/*.hpp, namespace cagecheck::detail) for its own tests
# and benchmarks, never installed: they include "slice/cover_arrangement.hpp" and so on, and get
# CGAL with the library's configuration (the same CGAL::Epeck on both sides: one definition rule).
add_library(cagecheck_internal INTERFACE)
target_include_directories(cagecheck_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(cagecheck_internal INTERFACE CGAL_USE_GMPXX=1 CGAL_HAS_NO_THREADS=1)
target_link_libraries(cagecheck_internal INTERFACE cagecheck CGAL::CGAL ${CAGECHECK_MPFR})
