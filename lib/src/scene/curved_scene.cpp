// Flattening a curved scene into the two polygonal scenes that decide it (docs/theory.md,
// "Curved outlines").
#include <cagecheck/scene/curved_scene.hpp>

#include "geometry/ring_geometry.hpp"

#include <algorithm>

namespace cagecheck {

bool CurvedScene::has_curves() const {
  return object || std::any_of(obstacles.begin(), obstacles.end(),
                               [](const std::optional<CurvedRegion>& o) { return o.has_value(); });
}

Rational default_flatten_tolerance(const CurvedScene& scene) {
  if (scene.flatten_tolerance) return *scene.flatten_tolerance;
  const std::vector<Point2> points =
      scene.object ? enclosing_points(*scene.object) : scene.scene.object.outer;
  if (points.empty()) return Rational(1, 1000);
  const geom::BoundingBox box = geom::bounding_box(points);
  const Rational size = std::max(box.width(), box.height());
  return size > 0 ? Rational(size / 1000) : Rational(1, 1000);
}

std::variant<FlattenedScene, FlattenProblem> flatten(const CurvedScene& curved,
                                                     const Rational& tolerance) {
  FlattenedScene out{curved.scene, curved.scene, tolerance, 0};
  if (curved.object) {
    auto b = region_bounds(*curved.object, tolerance);
    if (auto* p = std::get_if<RegionBoundsProblem>(&b)) return FlattenProblem{"object", p->message};
    const RegionBounds& bounds = std::get<RegionBounds>(b);
    out.inner.object = bounds.inner;
    out.outer.object = bounds.outer;
    out.pieces += bounds.pieces;
  }
  for (std::size_t i = 0; i < curved.obstacles.size(); ++i) {
    if (!curved.obstacles[i]) continue;
    const std::string element = "obstacles[" + std::to_string(i) + "]";
    auto b = region_bounds(*curved.obstacles[i], tolerance);
    if (auto* p = std::get_if<RegionBoundsProblem>(&b)) return FlattenProblem{element, p->message};
    const RegionBounds& bounds = std::get<RegionBounds>(b);
    // An obstacle is one ring: a curved one with a hole would need the hole's free space.
    if (!bounds.inner.holes.empty() || !bounds.outer.holes.empty())
      return FlattenProblem{element, "an obstacle has no holes (one closed curve)"};
    out.inner.obstacles[i].vertices = bounds.inner.outer;
    out.outer.obstacles[i].vertices = bounds.outer.outer;
    out.pieces += bounds.pieces;
  }
  return out;
}

}  // namespace cagecheck
