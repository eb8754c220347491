#include "scene/penetration.hpp"

#include "geometry/convex_overlap.hpp"

#include "geometry/certified_box.hpp"
#include "geometry/ring_geometry.hpp"

namespace cagecheck::detail {

std::vector<Penetration> penetrations_at(const Scene& scene,
                                         const std::vector<Ring>& body_triangles,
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
