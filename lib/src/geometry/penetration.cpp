#include "geometry/penetration.hpp"

#include "geometry/certified_box.hpp"
#include "geometry/ring_geometry.hpp"

namespace cagecheck::detail {
namespace {

// All of b lies weakly to the right of some edge line of a.
bool some_edge_separates(const Ring& a, const Ring& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point2& p = a[i];
    const Point2& q = a[(i + 1) % a.size()];
    bool separates = true;
    for (const Point2& v : b) {
      if (geom::orientation(p, q, v) > 0) {
        separates = false;
        break;
      }
    }
    if (separates) return true;
  }
  return false;
}

}  // namespace

bool convex_interiors_overlap(const Ring& a, const Ring& b) {
  return !some_edge_separates(a, b) && !some_edge_separates(b, a);
}

Rational squared_distance_to_triangle(const Point2& p, const Ring& triangle) {
  if (geom::side_of_ring(p, triangle) != geom::Side::Outside) return Rational(0);
  Rational best = geom::squared_distance_to_segment(p, triangle[0], triangle[1]);
  for (std::size_t i = 1; i < triangle.size(); ++i) {
    const Rational d =
        geom::squared_distance_to_segment(p, triangle[i], triangle[(i + 1) % triangle.size()]);
    if (d < best) best = d;
  }
  return best;
}

std::vector<Ring> placed(const std::vector<Ring>& body_triangles, const ExactRotation& rotation,
                         const Point2& position) {
  std::vector<Ring> out;
  out.reserve(body_triangles.size());
  for (const Ring& t : body_triangles) {
    Ring world;
    for (const Point2& v : t) {
      const Point2 r = rotation.apply(v);
      world.push_back(Point2{position.x + r.x, position.y + r.y});
    }
    out.push_back(std::move(world));
  }
  return out;
}

std::vector<Penetration> penetrations_at(const Scene& scene, const std::vector<Ring>& body_triangles,
                                         const std::vector<std::vector<Ring>>& obstacle_triangles,
                                         const ExactRotation& rotation, const Point2& position) {
  const std::vector<Ring> object = placed(body_triangles, rotation, position);
  std::vector<CertifiedBox> boxes;
  for (const Ring& t : object) boxes.push_back(box_of(t));
  std::vector<Penetration> out;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const Robot& robot = scene.robots[i];
    const Rational r2 = robot.radius * robot.radius;
    const CertifiedBox centre = box_of(robot.center, robot.center);
    const double radius = upper(robot.radius);
    for (std::size_t k = 0; k < object.size(); ++k) {
      // Boxes apart by more than the radius: this triangle is clear of the robot (no exact test).
      if (apart(boxes[k], centre, radius)) continue;
      if (squared_distance_to_triangle(robot.center, object[k]) < r2) {
        out.push_back(Penetration{"robots[" + std::to_string(i) + "]"});
        break;
      }
    }
  }
  for (std::size_t j = 0; j < obstacle_triangles.size(); ++j) {
    bool overlap = false;
    for (const Ring& t : object) {
      for (const Ring& o : obstacle_triangles[j]) {
        if (convex_interiors_overlap(t, o)) {
          overlap = true;
          break;
        }
      }
      if (overlap) break;
    }
    if (overlap) out.push_back(Penetration{"obstacles[" + std::to_string(j) + "]"});
  }
  return out;
}

}  // namespace cagecheck::detail
