// The scene about the object's start in doubles, for the planners that propose escape
// witnesses (turn_plan, straight_slide), and the few floating-point predicates they and the
// simulation (potential_fields, simulate) share. Only plans come from here: every witness is
// validated exactly before it counts (docs/theory.md, "Exactness": doubles never decide a verdict).
#pragma once

#include <cagecheck/geometry/vec2.hpp>
#include <cagecheck/scene/scene.hpp>

#include <cmath>
#include <utility>
#include <vector>

namespace cagecheck::detail {

using Vec = Vec2;

double distance_to_segment(Vec p, Vec a, Vec b);
/// The point of the closed segment [a, b] nearest p.
Vec closest_on_segment(Vec p, Vec a, Vec b);
/// Distance between the closed segments [a, b] and [c, d] (0 when they meet).
double segment_distance(Vec a, Vec b, Vec c, Vec d);
bool inside_ring(Vec p, const std::vector<Vec>& ring);

/// The object in its body frame (about the reference point), robots and obstacles relative to
/// the start.
struct FloatModel {
  std::vector<std::vector<Vec>> rings;  // outer first, then holes
  std::vector<Vec> centres;
  std::vector<double> radii;
  std::vector<std::vector<Vec>> obstacles;  // relative to the start
  /// A disc about each obstacle holding it (centre, radius), to skip far ones.
  std::vector<std::pair<Vec, double>> obstacle_discs;
  double rho = 0;

  bool inside_object(Vec p) const;
  /// Distance from p to the object (-1 inside it).
  double distance_to_object(Vec p) const;
  /// Clearance of the object turned by `angle` at the start: distance to the nearest robot
  /// surface or obstacle (negative when they overlap).
  double clearance(double angle) const { return clearance_at({0, 0}, angle); }
  /// The same with the reference point moved by `offset` from the start, at most `cap` (robots
  /// farther than that from the object are not measured). Edges that cross count as overlapping
  /// even where no vertex of one lies inside the other.
  double clearance_at(Vec offset, double angle, double cap = HUGE_VAL) const;
};

FloatModel float_model_of(const Scene& scene);

}  // namespace cagecheck::detail
