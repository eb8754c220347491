// The decentralized test's preconditions (docs/theory.md, "The paper's decentralized test"):
// the paper pairs each robot with its angular neighbours about the reference point and reads a
// closed chain of pairs as closure; that reading presumes at least three robots all around the
// object, none inside one of its holes, and no obstacles (which no robot's view holds). Each is
// checked with exact rationals.
#include <cagecheck/decentral/decentralized.hpp>

#include "geometry/ring_geometry.hpp"

#include <algorithm>

namespace cagecheck {
namespace {

Rational cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}

// The reference point lies strictly inside the convex hull of the robot centres: the centres'
// directions about it leave no gap of half a turn or more (a gap exactly half a turn puts it on
// the hull's boundary).
bool surrounded(const Scene& scene) {
  std::vector<Point2> centres;
  for (const Robot& r : scene.robots) {
    if (!(r.center == scene.reference)) centres.push_back(r.center);
  }
  std::sort(centres.begin(), centres.end(), [&](const Point2& a, const Point2& b) {
    return geom::polar_less(scene.reference, a, b);
  });
  // One direction per ray (centres on one ray are neighbours in polar order).
  std::vector<Point2> distinct;
  for (const Point2& c : centres) {
    const Point2 d{c.x - scene.reference.x, c.y - scene.reference.y};
    const bool same_ray = !distinct.empty() && cross(distinct.back(), d) == 0 &&
                          distinct.back().x * d.x + distinct.back().y * d.y > 0;
    if (!same_ray) distinct.push_back(d);
  }
  if (distinct.size() < 3) return false;
  for (std::size_t i = 0; i < distinct.size(); ++i) {
    if (cross(distinct[i], distinct[(i + 1) % distinct.size()]) <= 0) return false;
  }
  return true;
}

}  // namespace

std::vector<DecentralPrecondition> decentral_preconditions(const Scene& scene) {
  std::vector<DecentralPrecondition> out;
  const std::size_t n = scene.robots.size();
  out.push_back({"three-robots", n >= 3,
                 n >= 3
                     ? std::to_string(n) + " robots"
                     : "only " + std::to_string(n) +
                           " robot(s): a chain of neighbour pairs around the object needs three"});
  const bool around = surrounded(scene);
  out.push_back({"surrounding", around,
                 around ? "the robots surround the reference point"
                        : "the robots do not surround the reference point (it is not strictly "
                          "inside the convex hull "
                          "of their centres): the pairs of angular neighbours do not form a chain "
                          "around the object"});
  std::string in_hole;
  for (std::size_t i = 0; i < n && in_hole.empty(); ++i) {
    for (std::size_t h = 0; h < scene.object.holes.size(); ++h) {
      if (geom::side_of_ring(scene.robots[i].center, scene.object.holes[h]) == geom::Side::Inside) {
        in_hole = "robots[" + std::to_string(i) + "] is inside object.holes[" + std::to_string(h) +
                  "]: the test orders it with the robots outside, which it cannot be part of a "
                  "chain with";
        break;
      }
    }
  }
  out.push_back(
      {"no-robot-in-hole", in_hole.empty(), in_hole.empty() ? "no robot inside a hole" : in_hole});
  const std::size_t walls = scene.obstacles.size();
  out.push_back({"no-obstacles", walls == 0,
                 walls == 0
                     ? "no obstacles"
                     : std::to_string(walls) +
                           " obstacle(s): the test leaves them out (a robot's view holds "
                           "only its neighbours), so a cage they help to close is not seen"});
  return out;
}

}  // namespace cagecheck
