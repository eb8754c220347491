// Convex pieces merged from a triangulation (lib/src/convex_pieces.*, issue 7): every piece
// convex and counter-clockwise, together exactly as large as the polygon (so nothing lost or
// doubled: they are unions of its disjoint triangles), and fewer than the triangles.
#include "geometry/convex_pieces.hpp"
#include "geometry/ring_geometry.hpp"

#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

Rational area_of(const PolygonWithHoles& p) {
  Rational a = geom::twice_signed_area(p.outer);
  for (const Ring& h : p.holes) a += geom::twice_signed_area(h);  // holes are clockwise
  return a;
}

}  // namespace

TEST_CASE("merged convex pieces tile the object with fewer pieces", "[convex]") {
  for (const char* family : {"star", "nonconvex", "holed", "ring"}) {
    for (std::uint64_t i = 0; i < 12; ++i) {
      const Scene scene = generate_scene(family, 3, i);
      INFO(family << " #" << i);
      const PolygonWithHoles& body = scene.object;
      const std::vector<Ring> triangles = triangulate(body);
      const std::vector<Ring> pieces = merged_convex(triangles);
      CHECK(pieces.size() <= triangles.size());
      Rational total = 0;
      for (const Ring& piece : pieces) {
        REQUIRE(piece.size() >= 3);
        for (std::size_t k = 0; k < piece.size(); ++k) {
          // Strictly convex: no reflex and no collinear corner left.
          CHECK(geom::orientation(piece[k], piece[(k + 1) % piece.size()],
                                  piece[(k + 2) % piece.size()]) > 0);
        }
        total += geom::twice_signed_area(piece);
      }
      CHECK(total == area_of(body));
    }
  }
}

TEST_CASE("a convex polygon becomes one piece, an L two", "[convex]") {
  const Ring hexagon{{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
  CHECK(merged_convex(triangulate({hexagon, {}})).size() == 1);
  const Ring ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  CHECK(merged_convex(triangulate({ell, {}})).size() == 2);
}
