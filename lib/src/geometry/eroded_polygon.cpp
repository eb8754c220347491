#include "geometry/eroded_polygon.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/convex_pieces.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/triangulate.hpp"

namespace cagecheck::detail {

// The erosion of a convex set is the intersection of its edge half-planes moved inward by delta
// (a disc lies in every half-plane iff it lies in their intersection). An upper bound on each
// edge normal's length moves each line at least delta, so the clip lies inside the erosion.
std::optional<Ring> eroded_convex(const Ring& convex, const Rational& delta) {
  if (delta == 0) return convex;
  Ring out = convex;
  for (std::size_t i = 0; i < convex.size() && !out.empty(); ++i) {
    const Point2& p = convex[i];
    const Point2& q = convex[(i + 1) % convex.size()];
    const Rational a = q.y - p.y;  // interior on the left of p -> q: outward normal (a, b)
    const Rational b = p.x - q.x;
    out =
        clipped_convex(out, HalfPlane{a, b, a * p.x + b * p.y - delta * sqrt_upper(a * a + b * b)});
  }
  if (out.size() < 3 || geom::twice_signed_area(out) <= 0) return std::nullopt;
  return out;
}

std::vector<Ring> eroded_pieces(const Ring& polygon, const Rational& delta) {
  std::vector<Ring> out;
  for (const Ring& piece : merged_convex(ear_clipped_triangles(PolygonWithHoles{polygon, {}}))) {
    if (auto eroded = eroded_convex(piece, delta)) out.push_back(std::move(*eroded));
  }
  return out;
}

}  // namespace cagecheck::detail
