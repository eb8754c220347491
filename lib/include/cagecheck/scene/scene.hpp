// The scene model: object, disc robots, obstacles, threshold (docs/theory.md, "What the answers
// mean").
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rational.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// A disc-shaped robot, placed in the world. Its radius is positive.
struct Robot {
  Point2 center;
  Rational radius;
};

/// A static polygonal obstacle (wall, furniture), counter-clockwise after loading.
struct Obstacle {
  Ring vertices;
};

/// A body of the scene that the object overlaps at a pose (interiors overlap): what makes a
/// pose invalid.
struct Penetration {
  std::string element;  ///< `robots[3]` or `obstacles[0]`
};

/// Everything a closure question needs, in world coordinates at the object's current pose.
struct Scene {
  PolygonWithHoles object;       ///< the object at its current pose (theta = 0)
  Point2 reference;              ///< the object's reference point p0: rotation is about it
  bool reference_given = false;  ///< false: `reference` is the area centroid
  /// The object's centre of mass at its pose, for escape energy (`cagecheck energy`); empty: the
  /// area centroid (uniform density).
  std::optional<Point2> center_of_mass;
  std::vector<Robot> robots;
  std::vector<Obstacle> obstacles;
  std::optional<Rational> threshold;  ///< escape distance d; empty means infinity
  std::string name;                   ///< optional label from the file
  /// Optional: the verdict `cagecheck verify` must give (regression scenes); empty if absent.
  std::string expected_verdict;
  std::string source;  ///< where the scene came from (file path), for messages
};

}  // namespace cagecheck
