// Convex pieces merged from a triangulation (lib/src/convex_pieces.*, issue 7): every piece
// convex and counter-clockwise, together exactly as large as the polygon (so nothing lost or
// doubled: they are unions of its disjoint triangles), and fewer than the triangles.
#include "geometry/convex_pieces.hpp"
#include "geometry/ring_geometry.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/scene/generate.hpp>

#include <CGAL/convex_hull_2.h>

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

namespace {

// The oracle: the hull of every pairwise sum (how convex_sum was built before it merged edges).
ConvexPiece hull_of_all_sums(const ConvexPiece& a, const ConvexPiece& b) {
  std::vector<KPoint> sums;
  for (const KPoint& p : a) {
    for (const KPoint& q : b) sums.push_back(p + (q - CGAL::ORIGIN));
  }
  ConvexPiece hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  return hull;
}

ConvexPiece kernel_ring(const Ring& ring) {
  ConvexPiece out;
  for (const Point2& p : ring) out.push_back(to_kernel(p));
  return out;
}

}  // namespace

TEST_CASE("convex sums by merged edges are the hulls of all pairwise sums", "[convex]") {
  // Axis-parallel and parallel edges (a square and a rectangle share all four directions), a
  // vertical edge into and out of the lowest-leftmost corner, collinear corners left in an input,
  // disc polygons from both sides, and the convex pieces of generated objects: the same exact
  // points in the same order.
  std::vector<ConvexPiece> shapes = {
      kernel_ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}),
      kernel_ring({{-3, 2}, {5, 2}, {5, 4}, {-3, 4}}),
      kernel_ring({{0, 0}, {2, 1}, {0, 3}}),
      kernel_ring({{0, 0}, {1, -2}, {3, 0}, {0, 2}}),
      kernel_ring({{0, 0}, {1, 0}, {2, 0}, {2, 2}}),
      kernel_ring({{0, 1}, {0, 0}, {3, 1}}),
  };
  for (int m : {8, 13, 32}) {
    for (DiscBound bound : {DiscBound::Inscribed, DiscBound::Circumscribed})
      shapes.push_back(kernel_ring(disc_polygon(Rational(7, 10), m, bound)));
  }
  for (const char* family : {"star", "nonconvex", "holed"}) {
    for (std::uint64_t i = 0; i < 3; ++i) {
      for (const Ring& piece : merged_convex(triangulate(generate_scene(family, 3, i).object)))
        shapes.push_back(kernel_ring(piece));
    }
  }
  for (const ConvexPiece& a : shapes) {
    for (const ConvexPiece& b : shapes) REQUIRE(convex_sum(a, b) == hull_of_all_sums(a, b));
  }
}
