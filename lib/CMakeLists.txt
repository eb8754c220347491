add_library(cagecheck
  src/geometry/rational.cpp
  src/geometry/number_text.cpp
  src/geometry/ring_geometry.cpp
  src/io/scene_file.cpp
  src/io/svg_path.cpp
  src/io/svg_shapes.cpp
  src/io/svg_transform.cpp
  src/io/svg_drawing.cpp
  src/io/imported_scene_file.cpp
  src/io/mask_image.cpp
  src/io/curved_scene_file.cpp
  src/scene/curved_scene.cpp
  src/io/scene_problems.cpp
  src/io/text_file.cpp
  src/io/json_syntax.cpp
  src/io/nearest_name.cpp
  src/io/file_kind.cpp
  src/geometry/rotation.cpp
  src/geometry/disc_polygon.cpp
  src/scene/penetration.cpp
  src/geometry/convex_overlap.cpp
  src/geometry/exact_bounds.cpp
  src/geometry/convex_clip.cpp
  src/geometry/rotation_core.cpp
  src/geometry/eroded_polygon.cpp
  src/geometry/eroded_triangle.cpp
  src/closure/scene_frame.cpp
  src/scene/supported_range.cpp
  src/geometry/tiling_check.cpp
  src/geometry/rectangle_union.cpp
  src/geometry/triangulate.cpp
  src/closure/immobility.cpp
  src/witness/witness_validator.cpp
  src/witness/contact_turn.cpp
  src/witness/placed_boxes.cpp
  src/witness/witness_end.cpp
  # CGAL-heavy units, one job each so that two of them compile in parallel within memory.
  src/geometry/convex_pieces.cpp
  src/geometry/curved_region.cpp
  src/geometry/curve_enclosure.cpp
  src/geometry/elliptical_arc.cpp
  src/geometry/pixel_region.cpp
  src/geometry/rational_interval.cpp
  src/slice/cover_arrangement.cpp
  src/slice/cobstacle.cpp
  src/slice/hole_ring.cpp
  src/slice/holed_body.cpp
  src/slice/rounded_shape.cpp
  src/slice/slice_builder.cpp
  src/slice/window_clip.cpp
  src/slice/free_slice.cpp
  src/closure/energy_ceiling.cpp
  src/closure/escape_path.cpp
  src/closure/object_symmetry.cpp
  src/closure/arc_partition.cpp
  src/closure/arc_slices.cpp
  src/closure/arc_graph.cpp
  src/closure/lifted_reach.cpp
  src/closure/hull_links.cpp
  src/closure/forked_links.cpp
  src/closure/inner_start.cpp
  src/closure/bounds_tightening.cpp
  src/closure/cage_bounds.cpp
  src/closure/witness_building.cpp
  src/closure/escape_planner.cpp
  src/closure/pose_index.cpp
  src/closure/escape_shortcuts.cpp
  src/closure/certified_verifier.cpp
  src/closure/sampled_verifier.cpp
  src/closure/verdict.cpp
  src/closure/orientation_words.cpp
  src/closure/verify.cpp
  src/closure/curved_verify.cpp
  src/closure/incremental_verifier.cpp
  src/decentral/decentralized.cpp
  src/decentral/decentral_preconditions.cpp
  src/closure/planned_witness.cpp
  src/closure/retraced_escape.cpp
  src/closure/turn_plan.cpp
  src/closure/contact_release.cpp
  src/closure/turn_out_of_contact.cpp
  src/closure/float_model.cpp
  src/closure/straight_slide.cpp
  src/sim/potential_fields.cpp
  src/sim/simulate.cpp
  src/sim/interval_check.cpp
  src/sim/trajectory_check.cpp
  src/io/trajectory_file.cpp
  src/io/trajectory_report.cpp
  src/io/crosscheck_report.cpp
  src/io/energy_report.cpp
  src/io/margin_report.cpp
  src/io/region_report.cpp
  src/geometry/interval_filter.cpp
  src/scene/generate.cpp
  src/decentral/crosscheck.cpp
  src/quality/escape_energy.cpp
  src/quality/perturbation_candidates.cpp
  src/quality/robustness_margin.cpp
  src/quality/tightest_pose.cpp
  src/quality/caging_region.cpp
  src/io/slice_report.cpp
  src/io/verify_report.cpp
  src/io/witness_file.cpp
  src/io/batch_line.cpp
  src/io/decentral_report.cpp
  src/render/slice_drawing.cpp
  src/render/svg_canvas.cpp
  src/render/picture_panels.cpp
  src/render/render_svg.cpp
  src/render/html_report.cpp
  src/render/quality_pictures.cpp
  src/render/region_picture.cpp
  src/render/report_sections.cpp
  src/render/trajectory_page.cpp
)
add_library(cagecheck::cagecheck ALIAS cagecheck)

# The report page's style sheet and script live in files of their own; they are compiled in as
# raw string literals (render/report_assets.hpp), and the build reconfigures when they change.
file(READ src/render/report_page.css CAGECHECK_REPORT_STYLE)
file(READ src/render/report_page.js CAGECHECK_REPORT_SCRIPT)
foreach(asset IN ITEMS CAGECHECK_REPORT_STYLE CAGECHECK_REPORT_SCRIPT)
  if(${asset} MATCHES "\\)cagecheck_asset\"" OR ${asset} MATCHES "@")
    message(FATAL_ERROR "${asset}: a report asset may not hold ')cagecheck_asset\"' or '@'")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             src/render/report_page.css src/render/report_page.js)
configure_file(src/render/report_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cpp @ONLY)
target_sources(cagecheck PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cpp)
target_include_directories(cagecheck
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(cagecheck PUBLIC cxx_std_20)
# Public: the library's CGAL configuration must be every includer's, or a program that also
# instantiates CGAL would see two different CGAL::Epeck (one definition rule).
target_compile_definitions(cagecheck PUBLIC CGAL_USE_GMPXX=1 CGAL_HAS_NO_THREADS=1)
target_compile_options(cagecheck PRIVATE -Wall -Wextra)
# GMP and MPFR through imported targets of their pkg-config files (Debian's libgmp-dev and
# libmpfr-dev ship them); cagecheckConfig.cmake makes the same targets for the library's users.
find_package(PkgConfig REQUIRED)
pkg_check_modules(cagecheck_gmp REQUIRED IMPORTED_TARGET GLOBAL gmpxx gmp)
pkg_check_modules(cagecheck_mpfr REQUIRED IMPORTED_TARGET GLOBAL mpfr)
# SVG drawings and mask images for `cagecheck import` (docs/cli.md): pugixml and libpng.
pkg_check_modules(cagecheck_import REQUIRED IMPORTED_TARGET GLOBAL pugixml libpng)
# The public headers use gmpxx (Rational is mpq_class); CGAL, MPFR, pugixml, libpng and yaml-cpp
# are needed only
# to link the static library; nlohmann_json is header-only and compiled in.
target_link_libraries(cagecheck
  PUBLIC PkgConfig::cagecheck_gmp
  PRIVATE CGAL::CGAL PkgConfig::cagecheck_mpfr PkgConfig::cagecheck_import yaml-cpp
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# Position-independent always, not only when the Python module (a shared object that links the
# static library) is built: the flags must not change when tools/test.sh installs pybind11 after
# the quick start, or the whole library would compile again.
set_target_properties(cagecheck PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME cagecheck
                                           POSITION_INDEPENDENT_CODE ON)

# The library's internals (lib/src/<room>/*.hpp, namespace cagecheck::detail) for its own tests
# and benchmarks, never installed: they include "slice/cover_arrangement.hpp" and so on, and get
# CGAL with the library's configuration (the same CGAL::Epeck on both sides: one definition rule).
add_library(cagecheck_internal INTERFACE)
target_include_directories(cagecheck_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cagecheck_internal INTERFACE cagecheck CGAL::CGAL PkgConfig::cagecheck_mpfr)

# Installed: the public headers, the static library, cagecheckConfig.cmake with its version file
# (find_package(cagecheck 0.1 CONFIG) gives cagecheck::cagecheck), and cagecheck.pc
# (docs/library.md).
include(CMakePackageConfigHelpers)
install(TARGETS cagecheck EXPORT cagecheckTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/cagecheck DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(cagecheck_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cagecheck)
install(EXPORT cagecheckTargets NAMESPACE cagecheck:: DESTINATION ${cagecheck_cmake_dir})
configure_package_config_file(cagecheckConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cagecheckConfig.cmake INSTALL_DESTINATION ${cagecheck_cmake_dir})
# 0.x: a new minor version may change the interface, so only the same minor version satisfies.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cagecheckConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cagecheckConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/cagecheckConfigVersion.cmake
        DESTINATION ${cagecheck_cmake_dir})
file(RELATIVE_PATH cagecheck_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" cagecheck_pc_to_prefix "${cagecheck_pc_to_prefix}")
configure_file(cagecheck.pc.in ${CMAKE_CURRENT_BINARY_DIR}/cagecheck.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cagecheck.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
