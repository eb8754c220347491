#include "closure/immobility.hpp"

#include "geometry/certified_box.hpp"
#include "geometry/ring_geometry.hpp"

#include <array>
#include <vector>

namespace cagecheck::detail {
namespace {

using Row = std::array<Rational, 3>;

Row minus(const Row& a, const Row& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Row cross(const Row& a, const Row& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Rational dot(const Row& a, const Row& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The origin is strictly inside the convex hull of the rows: every plane through three rows that
// has all rows on one side has the origin strictly on that side too, and such planes exist.
bool origin_strictly_inside(const std::vector<Row>& rows) {
  bool any_plane = false;
  const std::size_t k = rows.size();
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      for (std::size_t l = j + 1; l < k; ++l) {
        const Row m = cross(minus(rows[j], rows[i]), minus(rows[l], rows[i]));
        if (m[0] == 0 && m[1] == 0 && m[2] == 0) continue;
        bool all_below = true;
        bool all_above = true;
        for (const Row& r : rows) {
          const int s = sgn(dot(m, minus(r, rows[i])));
          all_below = all_below && s <= 0;
          all_above = all_above && s >= 0;
        }
        if (!all_below && !all_above) continue;
        any_plane = true;
        const int origin = sgn(-dot(m, rows[i]));
        if (all_below && all_above) return false;  // all rows on one plane: no interior
        if (all_below && origin >= 0) return false;
        if (all_above && origin <= 0) return false;
      }
    }
  }
  return any_plane;
}

}  // namespace

bool first_order_immobilized(const Scene& scene) {
  const Point2& p0 = scene.reference;
  std::vector<const Ring*> rings{&scene.object.outer};
  for (const Ring& h : scene.object.holes) rings.push_back(&h);
  // An obstacle touching the object would add contacts this test does not analyse.
  for (const Obstacle& o : scene.obstacles) {
    for (const Ring* r : rings) {
      if (geom::rings_touch(*r, o.vertices)) return false;
    }
  }
  // Certified boxes skip the exact distance of edges that are clearly farther than the radius
  // (certified_box.hpp: the cull never skips a touching edge).
  std::vector<std::vector<CertifiedBox>> edge_boxes;
  for (const Ring* ring : rings) {
    edge_boxes.emplace_back();
    for (std::size_t e = 0; e < ring->size(); ++e)
      edge_boxes.back().push_back(box_of((*ring)[e], (*ring)[(e + 1) % ring->size()]));
  }
  std::vector<Row> rows;
  for (const Robot& robot : scene.robots) {
    const Rational r2 = robot.radius * robot.radius;
    const CertifiedBox centre = box_of(robot.center, robot.center);
    const double radius = upper(robot.radius);
    for (std::size_t k = 0; k < rings.size(); ++k) {
      const Ring* ring = rings[k];
      for (std::size_t e = 0; e < ring->size(); ++e) {
        if (apart(edge_boxes[k][e], centre, radius)) continue;
        const Point2& a = (*ring)[e];
        const Point2& b = (*ring)[(e + 1) % ring->size()];
        if (geom::squared_distance_to_segment(robot.center, a, b) != r2) continue;
        // The closest point of the edge: the contact (a vertex contact appears for both edges,
        // with the same row, which changes nothing).
        const Rational dx = b.x - a.x, dy = b.y - a.y;
        Rational t =
            ((robot.center.x - a.x) * dx + (robot.center.y - a.y) * dy) / (dx * dx + dy * dy);
        if (t < 0) t = 0;
        if (t > 1) t = 1;
        const Point2 q{a.x + t * dx, a.y + t * dy};
        const Rational nx = robot.center.x - q.x, ny = robot.center.y - q.y;
        // J(q - p0) = (-(q.y - p0.y), q.x - p0.x): the velocity of q under a unit rotation.
        const Rational moment = -(q.y - p0.y) * nx + (q.x - p0.x) * ny;
        rows.push_back(Row{nx, ny, moment});
      }
    }
  }
  if (rows.size() < 4 || rows.size() > 60) return false;  // 4 contacts at least; keep it cheap
  return origin_strictly_inside(rows);
}

}  // namespace cagecheck::detail
