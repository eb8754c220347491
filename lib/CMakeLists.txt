add_library(cagecheck
  src/rational.cpp
  src/ring_geometry.cpp
  src/scene_parse.cpp
  src/text_file.cpp
  src/json_syntax.cpp
  src/nearest_name.cpp
  src/rotation.cpp
  src/disc_polygon.cpp
  src/penetration.cpp
  src/exact_bounds.cpp
  src/eroded_triangle.cpp
  src/scene_frame.cpp
  src/supported_range.cpp
  src/tiling_check.cpp
  src/immobility.cpp
  src/witness_validator.cpp
  src/contact_turn.cpp
  src/witness_end.cpp
  # CGAL-heavy units, one job each so that two of them compile in parallel within memory.
  src/convex_pieces.cpp
  src/cover_arrangement.cpp
  src/cobstacle.cpp
  src/rounded_shape.cpp
  src/slice_builder.cpp
  src/window_clip.cpp
  src/free_slice.cpp
  src/escape_path.cpp
  src/certified_verifier.cpp
  src/sampled_verifier.cpp
  src/verify.cpp
  src/decentralized.cpp
  src/decentral_preconditions.cpp
  src/turn_plan.cpp
  src/contact_release.cpp
  src/turn_out_of_contact.cpp
  src/float_model.cpp
  src/straight_slide.cpp
  src/potential_fields.cpp
  src/simulate.cpp
  src/trajectory_io.cpp
  src/interval_filter.cpp
  src/generate.cpp
  src/crosscheck.cpp
  src/report.cpp
  src/verify_report.cpp
  src/decentral_report.cpp
  src/slice_drawing.cpp
  src/svg_canvas.cpp
  src/picture_panels.cpp
  src/render_svg.cpp
  src/html_report.cpp
)
add_library(cagecheck::cagecheck ALIAS cagecheck)
target_include_directories(cagecheck PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(cagecheck PUBLIC cxx_std_20)
target_compile_definitions(cagecheck PRIVATE CGAL_USE_GMPXX=1 CGAL_HAS_NO_THREADS=1)
target_compile_options(cagecheck PRIVATE -Wall -Wextra)
find_library(CAGECHECK_GMPXX gmpxx REQUIRED)
find_library(CAGECHECK_GMP gmp REQUIRED)
find_library(CAGECHECK_MPFR mpfr REQUIRED)
target_link_libraries(cagecheck
  PUBLIC ${CAGECHECK_GMPXX} ${CAGECHECK_GMP}
  PRIVATE CGAL::CGAL ${CAGECHECK_MPFR} yaml-cpp nlohmann_json::nlohmann_json)
