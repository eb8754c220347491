#include "closure/energy_ceiling.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/ring_geometry.hpp"

#include <algorithm>

namespace cagecheck::detail {

Ceiling local_ceiling(const SceneFrame& frame, const Ceiling& world) {
  const Point2& o = frame.origin();
  return Ceiling{world.up, (world.level - world.up.x * o.x - world.up.y * o.y) / frame.unit()};
}

std::optional<Ring> ceiling_region(const Scene& scene, const Ceiling& ceiling,
                                   const std::optional<Rational>& threshold) {
  const Point2& p0 = scene.reference;
  const auto off = [&](const Point2& p) {
    return std::max(Rational(abs(p.x - p0.x)), Rational(abs(p.y - p0.y)));
  };
  Rational reach = 1;
  for (const Point2& p : scene.object.outer) reach = std::max(reach, off(p));
  for (const Robot& r : scene.robots) reach = std::max(reach, Rational(off(r.center) + r.radius));
  for (const Obstacle& o : scene.obstacles) {
    for (const Point2& p : o.vertices) reach = std::max(reach, off(p));
  }
  Rational m = 4 * reach;
  if (threshold) m += 2 * *threshold;
  const Ring box{
      {p0.x - m, p0.y - m}, {p0.x + m, p0.y - m}, {p0.x + m, p0.y + m}, {p0.x - m, p0.y + m}};
  // Above the ceiling: up . p >= level, that is -up . p <= -level.
  const Ring above = clipped_convex(box, HalfPlane{-ceiling.up.x, -ceiling.up.y, -ceiling.level});
  if (above.size() < 3 || geom::twice_signed_area(above) <= 0) return std::nullopt;
  return above;
}

}  // namespace cagecheck::detail
