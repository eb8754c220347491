// The scene model: object, disc robots, obstacles, threshold (docs/theory.md, "What the answers mean").
#pragma once

#include <cagecheck/geometry/rational.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// A point or vector in the plane, exact.
struct Point2 {
  Rational x;
  Rational y;
  friend bool operator==(const Point2&, const Point2&) = default;
};

/// A closed polygonal chain given by its vertices; the last vertex joins the first.
using Ring = std::vector<Point2>;

/// A polygon with holes. After loading, `outer` is counter-clockwise and every hole clockwise.
struct PolygonWithHoles {
  Ring outer;
  std::vector<Ring> holes;
};

/// A disc-shaped robot, placed in the world. Its radius is positive.
struct Robot {
  Point2 center;
  Rational radius;
};

/// A static polygonal obstacle (wall, furniture), counter-clockwise after loading.
struct Obstacle {
  Ring vertices;
};

/// Everything a closure question needs, in world coordinates at the object's current pose.
struct Scene {
  PolygonWithHoles object;  ///< the object at its current pose (theta = 0)
  Point2 reference;         ///< the object's reference point p0: rotation is about it
  bool reference_given = false;  ///< false: `reference` is the area centroid
  std::vector<Robot> robots;
  std::vector<Obstacle> obstacles;
  std::optional<Rational> threshold;  ///< escape distance d; empty means infinity
  std::string name;                   ///< optional label from the file
  /// Optional: the verdict `cagecheck verify` must give (regression scenes); empty if absent.
  std::string expected_verdict;
  std::string source;                 ///< where the scene came from (file path), for messages
};

}  // namespace cagecheck
