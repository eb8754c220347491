// A scene in its own units (issue 18, docs/theory.md "Position and unit"): the reference point at
// the origin and lengths in units of the object's extent about it. Every verdict-deciding step is
// exact, but the verifier's doubles (plans, rounding margins, the window's grid, filters) are
// not: working in the scene's own frame makes them, and so the verdict and the number of arcs,
// independent of where the scene lies and of its unit. The map is an exact similarity.
#pragma once

#include <cagecheck/scene/scene.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include "scene/supported_range.hpp"

#include <optional>

namespace cagecheck::detail {

class SceneFrame {
 public:
  /// The frame of `scene`: origin at its reference point, unit its object's extent (the largest
  /// |x - x0| or |y - y0| over the outer vertices: exact, positive, and scaled along with the
  /// scene by any factor, moved along by any translation).
  explicit SceneFrame(const Scene& scene);

  const Point2& origin() const { return origin_; }
  const Rational& unit() const { return unit_; }

  /// The scene in this frame (reference point (0, 0), object extent 1), threshold included.
  Scene local(const Scene& scene) const;
  Point2 to_local(const Point2& world) const;
  Point2 to_world(const Point2& local) const;
  /// A witness of the local scene as one of the world scene (positions mapped, rotations kept).
  EscapeWitness to_world(EscapeWitness local) const;
  /// A local length as a world length, rounded to a double outwards (up or down).
  double length_up(double local) const;
  double length_down(double local) const;

 private:
  Point2 origin_;
  Rational unit_;
};

}  // namespace cagecheck::detail
