#include "convex_pieces.hpp"

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <iterator>
#include <stdexcept>

namespace cagecheck::detail {

std::vector<Ring> triangulate(const PolygonWithHoles& polygon) {
  using Polygon = CGAL::Polygon_2<Kernel>;
  const auto outer_points = to_kernel(polygon.outer);
  CGAL::Polygon_with_holes_2<Kernel> pwh(Polygon(outer_points.begin(), outer_points.end()));
  for (const Ring& hole : polygon.holes) {
    const auto hole_points = to_kernel(hole);
    pwh.add_hole(Polygon(hole_points.begin(), hole_points.end()));
  }
  std::vector<Polygon> triangles;
  CGAL::Polygon_triangulation_decomposition_2<Kernel> decompose;
  decompose(pwh, std::back_inserter(triangles));
  std::vector<Ring> out;
  out.reserve(triangles.size());
  for (Polygon& t : triangles) {
    if (t.is_clockwise_oriented()) t.reverse_orientation();
    Ring ring;
    for (const KPoint& p : t.vertices()) ring.push_back(to_point(p));
    out.push_back(std::move(ring));
  }
  if (out.empty()) throw std::logic_error("triangulate: no triangles for a polygon of nonzero area");
  return out;
}

ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b) {
  std::vector<KPoint> sums;
  sums.reserve(a.size() * b.size());
  for (const KPoint& p : a) {
    for (const KPoint& q : b) sums.push_back(p + (q - CGAL::ORIGIN));
  }
  ConvexPiece hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  return hull;  // counter-clockwise, extreme points only
}

}  // namespace cagecheck::detail
