// Escape witnesses from the arc graph (docs/theory.md, "The graph, and the two proofs",
// "Escape"): a path of the inner graph made into poses — translations inside inner components at
// each arc's sample rotation, turns in place at points two neighbouring arcs share — then
// shortened and checked by the independent validator before anything is reported.
#pragma once

#include "closure/arc_graph.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <memory>
#include <optional>

namespace cagecheck::detail {

/// The validator of one scene, built on first use and kept for every witness.
class LazyWitnessValidator {
 public:
  LazyWitnessValidator(const Scene& scene, const std::optional<Rational>& threshold)
      : scene_(scene), threshold_(threshold) {}
  const WitnessValidator& get() {
    if (!validator_) validator_ = std::make_unique<WitnessValidator>(scene_, threshold_);
    return *validator_;
  }

 private:
  const Scene& scene_;
  std::optional<Rational> threshold_;
  std::unique_ptr<WitnessValidator> validator_;
};

/// Radius, about the start, beyond which no robot or obstacle is met even by the object
/// (reach > M + rho), and beyond the threshold: a pose this far out ends an escape witness.
Rational escape_reach(const Scene& scene, const Rational& rho,
                      const std::optional<Rational>& threshold);

/// The escape reach, and beyond every vertex of the arrangement (the slice's path planner works
/// inside a box of this half-width).
FT far_distance(const CoverArrangement& arrangement, const Rational& reach, const KPoint& start);

/// Runs of translations at one rotation, shortened greedily: from each waypoint, straight to the
/// farthest later waypoint of the run that the validator's translation test accepts (exact,
/// against the real robots and obstacles). The whole witness is validated afterwards anyway.
EscapeWitness shortened(const EscapeWitness& witness, const WitnessValidator& validator);

/// The poses along the inner search's path from the start to its escaping node (not yet
/// shortened or validated). `release`: the first translation away from contacts at the start,
/// if the inner graph starts there.
EscapeWitness witness_along(const ArcSearch& inner, const ArcPartition& partition,
                            ArcSlices& slices, const Scene& scene,
                            const std::optional<Point2>& release, const Rational& reach,
                            const Deadline& deadline);

}  // namespace cagecheck::detail
