#include "slice/hole_ring.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"

namespace cagecheck::detail {
namespace {

bool convex_ccw(const Ring& ring) {
  if (ring.size() < 3) return false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    const Point2& c = ring[(i + 2) % ring.size()];
    if (geom::orientation(a, b, c) <= 0) return false;
  }
  return true;
}

// The convex ring with every edge line moved inward by `radius` times a bound of its normal's
// length (`upper`: at least the radius, so that a disc of that radius about any point left lies
// in the ring; otherwise at most the radius, so that what is left holds every such centre).
Ring moved_in(const Ring& ring, const Rational& radius, bool upper) {
  Ring out = ring;
  for (std::size_t i = 0; i < ring.size() && out.size() >= 3; ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    // Inside: n . x <= n . a with the outward normal n = (dy, -dx) of the edge a -> b.
    const Rational nx = b.y - a.y, ny = a.x - b.x;
    const Rational length_squared = nx * nx + ny * ny;
    const Rational length = upper ? sqrt_upper(length_squared) : sqrt_lower(length_squared);
    out = clipped_convex(out, HalfPlane{nx, ny, nx * a.x + ny * a.y - radius * length});
  }
  return out;
}

// Every corner of `inner` strictly inside the convex counter-clockwise ring `outer`.
bool strictly_inside(const Ring& inner, const Ring& outer) {
  for (const Point2& p : inner) {
    for (std::size_t i = 0; i < outer.size(); ++i) {
      if (geom::orientation(outer[i], outer[(i + 1) % outer.size()], p) <= 0) return false;
    }
  }
  return true;
}

}  // namespace

bool one_convex_hole(const PolygonWithHoles& body) {
  return body.holes.size() == 1 && convex_ccw(geom::oriented(body.outer, true)) &&
         convex_ccw(geom::oriented(body.holes.front(), true));
}

std::optional<HoleRing> hole_ring(const PolygonWithHoles& body, const Rational& radius,
                                  const ExactRotation& spread) {
  if (!one_convex_hole(body)) return std::nullopt;
  const Ring inside = moved_in(geom::oriented(body.outer, true), radius, true);
  const Ring centres_in_hole = moved_in(geom::oriented(body.holes.front(), true), radius, false);
  if (inside.size() < 3 || centres_in_hole.size() < 3) return std::nullopt;
  if (!(geom::twice_signed_area(inside) > 0) || !(geom::twice_signed_area(centres_in_hole) > 0))
    return std::nullopt;
  const auto core = rotation_core(inside, spread);
  const auto swept = swept_hull(centres_in_hole, spread);
  if (!core || !swept || core->size() < 3) return std::nullopt;
  if (!strictly_inside(*swept, *core)) return std::nullopt;
  return HoleRing{*core, *swept};
}

}  // namespace cagecheck::detail
