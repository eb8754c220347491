// Escape witnesses and their independent validator (docs/theory.md, "Over every orientation").
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// One pose of an escape path: the reference point's position (world coordinates, exact), the
/// exact rotation relative to the file's pose, and its angle unwrapped along the path (radians;
/// a label that tells turns apart, the rotation itself is exact).
struct WitnessPose {
  Point2 position;
  ExactRotation rotation;
  double theta = 0.0;
};

/// A path of poses joined by linear interpolation. Each leg either translates at a fixed exact
/// rotation, or rotates in place between two exact rotations; `splits[i]` (radians, unwrapped)
/// is, for a rotation leg i (from pose i to pose i+1), the angle at which the validator switches
/// from bounding the motion around the first rotation to bounding it around the second.
/// Translation legs have NaN there.
struct EscapeWitness {
  std::vector<WitnessPose> poses;
  std::vector<double> splits;
};

/// The validator's answer: valid, or the first problem found (leg index and what failed).
struct WitnessCheck {
  bool valid = false;
  std::string problem;
};

/// Checks exactly, with no arrangements, that the witness is a collision-free motion (touching
/// allowed) from the file's pose to a pose farther than the threshold from the start or, with no
/// threshold, farther than M + rho (M: the radius about the start holding every robot and
/// obstacle; rho: the object's radius about its reference point), from where the object can
/// translate to infinity.
/// - translation at rotation R from p to p': every robot centre stays at distance >= r from the
///   swept object, and no swept triangle of the object overlaps an obstacle's interior;
/// - rotation in place at p from R_a to R_b split at phi: with delta_a >= |phi - angle(R_a)| and
///   eps_a = rho delta_a (rounded up), the object at R_a keeps distance >= r + eps_a from every
///   robot centre and >= eps_a from every obstacle (same for b): every point of the object moves
///   at most rho |theta - theta_a| <= eps_a while the angle is between angle(R_a) and phi.
/// `threshold`: empty for infinity.
WitnessCheck validate_witness(const Scene& scene, const EscapeWitness& witness,
                              const std::optional<Rational>& threshold);

/// The same validator, kept for several checks of one scene (it triangulates and checks the
/// triangulation once).
class WitnessValidator {
 public:
  WitnessValidator(const Scene& scene, const std::optional<Rational>& threshold);
  ~WitnessValidator();
  WitnessValidator(const WitnessValidator&) = delete;
  WitnessValidator& operator=(const WitnessValidator&) = delete;

  WitnessCheck check(const EscapeWitness& witness) const;
  /// The object translating at `rotation` from `from` to `to` stays clear of every robot and
  /// obstacle (touching allowed): the test of one translation leg.
  bool translation_clear(const ExactRotation& rotation, const Point2& from, const Point2& to) const;
  /// The pose ends an escape: its reference point lies beyond the threshold, or (no threshold)
  /// beyond every robot and obstacle (M + rho), the test of a witness's last pose.
  bool ends_escape(const WitnessPose& pose) const;
  /// The path without its end condition: it starts at the file's pose and every leg is clear
  /// (a path that need not escape, such as a first turn out of a contact).
  WitnessCheck check_path(const EscapeWitness& witness) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagecheck
