#include "slice/hole_ring.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/convex_overlap.hpp"
#include "geometry/eroded_polygon.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"

namespace cagecheck::detail {
namespace {

// The convex ring with every edge line moved inward by `radius` times a lower bound of its
// normal's length (at most the radius: what is left holds every centre whose disc of that radius
// lies in the ring). eroded_convex is the same with the upper bound.
Ring eroded_at_most(const Ring& ring, const Rational& radius) {
  Ring out = ring;
  for (std::size_t i = 0; i < ring.size() && out.size() >= 3; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    // Inside: n . x <= n . a with the outward normal n = (dy, -dx) of the edge a -> b.
    const Rational nx = b.y - a.y, ny = a.x - b.x;
    out = clipped_convex(
        out, HalfPlane{nx, ny, nx * a.x + ny * a.y - radius * sqrt_lower(nx * nx + ny * ny)});
  }
  return out;
}

}  // namespace

bool convex_with_convex_holes(const PolygonWithHoles& body) {
  if (body.holes.empty() || !strictly_convex_ccw(geom::oriented(body.outer, true))) return false;
  for (const Ring& h : body.holes) {
    if (!strictly_convex_ccw(geom::oriented(h, true))) return false;
  }
  return true;
}

std::optional<HoleRing> hole_ring(const PolygonWithHoles& body, const Rational& radius,
                                  const ExactRotation& spread) {
  if (!convex_with_convex_holes(body)) return std::nullopt;
  // P: a disc of the radius about any of its points lies in the outer ring.
  const auto inside = eroded_convex(geom::oriented(body.outer, true), radius);
  if (!inside) return std::nullopt;
  const auto core = rotation_core(*inside, spread);
  if (!core || core->size() < 3) return std::nullopt;
  HoleRing ring{*core, {}};
  for (const Ring& h : body.holes) {
    const Ring centres = eroded_at_most(geom::oriented(h, true), radius);
    // Nothing left: no centre's disc fits this hole, which takes nothing from the region. A point
    // or a segment left (a disc that just fits, touching) is no region: no set at all.
    if (centres.empty()) continue;
    if (centres.size() < 3 || !(geom::twice_signed_area(centres) > 0)) return std::nullopt;
    const auto swept = swept_hull(centres, spread);
    if (!swept || !convex_strictly_inside(*swept, *core)) return std::nullopt;
    for (const Ring& other : ring.holes) {
      if (!convex_strictly_apart(*swept, other)) return std::nullopt;
    }
    ring.holes.push_back(*swept);
  }
  return ring;
}

}  // namespace cagecheck::detail
