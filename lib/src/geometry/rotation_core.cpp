#include "geometry/rotation_core.hpp"

#include "geometry/cgal_kernel.hpp"
#include "geometry/convex_clip.hpp"

#include <CGAL/convex_hull_2.h>

#include <iterator>

namespace cagecheck::detail {
namespace {

// Bodies of up to this many corners are cut one constraint at a time (as they always were).
constexpr std::size_t kCornersClippedInTurn = 16;

// The inside of edge a -> b of a counter-clockwise ring as n . x <= h, n the outward normal.
HalfPlane edge_half_plane(const Point2& a, const Point2& b) {
  const Rational nx = b.y - a.y;
  const Rational ny = a.x - b.x;
  return HalfPlane{nx, ny, nx * a.x + ny * a.y};
}

HalfPlane turned(const HalfPlane& h, const ExactRotation& r) {
  // R applied to the normal; a rotation about the origin keeps each line's distance to it.
  return HalfPlane{r.cos * h.a - r.sin * h.b, r.sin * h.a + r.cos * h.b, h.c};
}

Ring turned(const Ring& ring, const ExactRotation& r) {
  Ring out;
  out.reserve(ring.size());
  for (const Point2& p : ring) out.push_back(r.apply(p));
  return out;
}

}  // namespace

std::optional<Ring> rotation_core(const Ring& body, const ExactRotation& spread) {
  if (!(spread.angle_upper <= kMaxCoreSpread) || spread.angle_lower < 0) return std::nullopt;
  const ExactRotation back = spread.inverse();
  // Start from R_alpha K (its own edges are the constraints turned one way) and cut it by the
  // edges turned the other way and by the moved-in middle lines: for each edge, the set that
  // satisfies n(phi) . x <= h for every |phi| <= alpha contains the three constraints' common
  // part (docs/theory.md, "Rotation cores", the middle-line argument).
  // A body of many corners (a filled outline: docs/theory.md, "Objects with convex holes") has
  // its constraints met at once, each corner where two of their lines meet: clipped one after
  // another, each crossing of a crossing doubles the numbers' length. Where that finds no
  // polygon with interior, the clipping below decides, as it does for every small body.
  if (body.size() > kCornersClippedInTurn) {
    std::vector<HalfPlane> planes;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const HalfPlane h = edge_half_plane(body[i], body[(i + 1) % body.size()]);
      planes.push_back(turned(h, spread));
      planes.push_back(turned(h, back));
      if (h.c > 0) planes.push_back(HalfPlane{h.a, h.b, h.c * spread.cos});
    }
    if (std::optional<Ring> core = half_plane_polygon(std::move(planes))) return core;
  }
  Ring core = turned(body, spread);
  for (std::size_t i = 0; i < body.size() && core.size() >= 3; ++i) {
    const HalfPlane h = edge_half_plane(body[i], body[(i + 1) % body.size()]);
    core = clipped_convex(core, turned(h, back));
    if (h.c > 0 && core.size() >= 3)
      core = clipped_convex(core, HalfPlane{h.a, h.b, h.c * spread.cos});
  }
  if (core.size() < 3) return std::nullopt;
  return core;
}

std::optional<Ring> swept_hull(const Ring& body, const ExactRotation& spread) {
  if (!(spread.angle_upper <= kMaxCoreSpread) || spread.angle_lower < 0) return std::nullopt;
  const ExactRotation back = spread.inverse();
  // Each corner's arc lies between its chord and the tangents at its ends (docs/theory.md,
  // "Rotation cores"), so in the triangle of the three points; the turned body is the hull of its
  // turned corners.
  std::vector<KPoint> points;
  for (const Point2& v : body) {
    points.push_back(to_kernel(spread.apply(v)));
    points.push_back(to_kernel(back.apply(v)));
    points.push_back(to_kernel(Point2{v.x / spread.cos, v.y / spread.cos}));
  }
  std::vector<KPoint> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Ring out;
  for (const KPoint& p : hull) out.push_back(to_point(p));
  return out;
}

}  // namespace cagecheck::detail
