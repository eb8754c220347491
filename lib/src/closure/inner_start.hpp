// Where the inner graph starts (docs/theory.md, "Contact at the start"): the reference point,
// or, when the object touches a robot or obstacle at its pose and the inner start slice covers
// the reference point, the end of one short translation away from the contacts that the
// validator accepts exactly; every escape witness then begins with that leg.
#pragma once

#include "closure/witness_building.hpp"

#include <optional>

namespace cagecheck::detail {

class InnerStart {
 public:
  InnerStart(const Scene& scene, const Rational& rho, const Deadline& deadline)
      : scene_(scene), rho_(rho), deadline_(deadline), start_(to_kernel(scene.reference)) {}

  /// The inner graph's start for the current disc polygons (worked out again when they change).
  KPoint at(ArcSlices& slices, LazyWitnessValidator& validator);
  /// The translation's end, when the inner graph does not start at the reference point.
  const std::optional<Point2>& release() const { return release_; }

 private:
  const Scene& scene_;
  Rational rho_;
  const Deadline& deadline_;
  KPoint start_;
  KPoint found_;
  std::optional<Point2> release_;
  int found_for_vertices_ = -1;
};

}  // namespace cagecheck::detail
