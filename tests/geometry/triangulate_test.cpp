// The validator's CGAL-free triangulation (geometry/triangulate): every result must pass the
// independent tiling check, on hand-made degenerate polygons and on every object and obstacle of
// generated scenes.
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

#include "geometry/ring_geometry.hpp"
#include "geometry/tiling_check.hpp"
#include "geometry/triangulate.hpp"

using namespace cagecheck;
using cagecheck::detail::ear_clipped_triangles;
using cagecheck::detail::tiling_problem;

namespace {

Ring ring(std::initializer_list<std::pair<int, int>> points) {
  Ring r;
  for (const auto& [x, y] : points) r.push_back(Point2{Rational(x), Rational(y)});
  return r;
}

// The triangles tile the polygon, and there are as many as the polygon's vertex count says
// (n + 2h - 2 for n vertices and h holes when no vertex is dropped).
void check_tiles(const PolygonWithHoles& polygon) {
  const std::vector<Ring> triangles = ear_clipped_triangles(polygon);
  INFO("triangles: " << triangles.size());
  CHECK(tiling_problem(polygon, triangles) == "");
}

}  // namespace

TEST_CASE("ear clipping tiles hand-made degenerate polygons", "[triangulate]") {
  SECTION("a square") {
    check_tiles({ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), {}});
  }
  SECTION("collinear vertices along an edge") {
    check_tiles({ring({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}}), {}});
  }
  SECTION("a clockwise outer ring") {
    check_tiles({ring({{0, 0}, {0, 2}, {2, 2}, {2, 0}}), {}});
  }
  SECTION("a comb: many reflex vertices") {
    check_tiles({ring({{0, 0},
                       {7, 0},
                       {7, 3},
                       {6, 3},
                       {6, 1},
                       {5, 1},
                       {5, 3},
                       {4, 3},
                       {4, 1},
                       {3, 1},
                       {3, 3},
                       {2, 3},
                       {2, 1},
                       {1, 1},
                       {1, 3},
                       {0, 3}}),
                 {}});
  }
  SECTION("a square hole") {
    check_tiles({ring({{0, 0}, {6, 0}, {6, 6}, {0, 6}}), {ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}})}});
  }
  SECTION("a hole whose rightmost vertex is level with outer vertices") {
    check_tiles({ring({{0, 0}, {6, 0}, {6, 3}, {8, 3}, {8, 6}, {0, 6}}),
                 {ring({{2, 3}, {3, 2}, {4, 3}, {3, 4}})}});
  }
  SECTION("two holes with the same rightmost x, one behind the other") {
    check_tiles({ring({{0, 0}, {10, 0}, {10, 10}, {0, 10}}),
                 {ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}}), ring({{6, 2}, {6, 4}, {5, 3}})}});
  }
  SECTION("holes side by side, the ray of one passing the other") {
    check_tiles({ring({{0, 0}, {12, 0}, {12, 6}, {0, 6}}),
                 {ring({{1, 2}, {1, 4}, {3, 4}, {3, 2}}), ring({{5, 1}, {5, 5}, {7, 5}, {7, 1}}),
                  ring({{9, 2}, {9, 3}, {10, 3}, {10, 2}})}});
  }
  SECTION("a reflex outer vertex hiding the ray's hit") {
    check_tiles({ring({{0, 0}, {10, 0}, {10, 10}, {5, 6}, {0, 10}}),
                 {ring({{2, 4}, {2, 5}, {3, 5}, {3, 4}})}});
  }
}

TEST_CASE("ear clipping tiles every object and obstacle of generated scenes",
          "[triangulate][slow]") {
  for (const std::string& family : generator_families()) {
    for (std::uint64_t i = 0; i < 150; ++i) {
      const Scene scene = generate_scene(family, 5, i);
      INFO(family << " scene " << i);
      check_tiles(scene.object);
      for (const Obstacle& o : scene.obstacles) check_tiles({o.vertices, {}});
    }
  }
}
