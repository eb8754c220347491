// How much energy an escape needs under gravity: a certified bracket on the escape energy
// (docs/theory.md, "Escape energy").
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <optional>
#include <string>

namespace cagecheck {

struct EnergyOptions {
  /// The gravity vector (nonzero; any length). Energies per unit mass are rises of -g . x, the
  /// centre of mass's height times |g|.
  Point2 gravity{Rational(0), Rational(-1)};
  std::optional<Rational> mass;  ///< for energies in joules (mass times energy per unit mass)
  /// Each verify's limits (20 s by default); the lower bound's verifies add the ceiling.
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 20;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
  double tolerance = 0.05;     ///< the bisection stops when the bracket is this narrow (relative)
  int steps = 20;              ///< at most this many bisection steps
  double time_budget = 600.0;  ///< seconds for the whole search
};

/// What `energy` proves, in energy per unit mass (the rise of -g . c for the centre of mass c,
/// exact). `lower`: every escape lifts the centre of mass by more (the object is proven caged
/// below that level). `upper`: a validated escape (`witness`, in the scene with its reference
/// point moved to the centre of mass) whose highest pose (`peak`) is that high.
struct EnergyReport {
  Verdict verdict = Verdict::Undecided;  ///< verify on the scene itself
  Point2 center_of_mass;
  bool infinite = false;  ///< caged (or immobilized): no escape at any energy
  bool zero = false;      ///< an escape that never rises above the start
  std::optional<Rational> lower;
  std::optional<Rational> upper;
  std::optional<EscapeWitness> witness;
  std::size_t peak = 0;
  /// Rational bounds on |g|, for heights rounded outwards: lower / gravity_upper is a height
  /// below the true one, upper / gravity_lower above it.
  Rational gravity_lower{1}, gravity_upper{1};
  std::string note;
  int verifies = 0;
  /// Of them, those started from an earlier probe's proven arcs (IncrementalVerifier).
  int verifies_from_earlier_arcs = 0;
  /// Of them, those answered by an earlier probe's escape, followed again and validated for the
  /// probe's scene (IncrementalVerifier: no slices at all).
  int verifies_from_earlier_escapes = 0;
  double seconds = 0.0;
};

/// The scene with its reference point at the object's centre of mass (scene.center_of_mass, or
/// the area centroid): the same placements, rotations now about the centre of mass.
Scene centered_on_mass(const Scene& scene);

/// The largest rise of up . p along the witness's poses above its first (p the reference
/// point; translation legs are straight, rotation legs keep p): the exact rise of that path.
Rational witness_rise(const EscapeWitness& witness, const Point2& up);

/// The bracket on the scene's escape energy. Throws std::invalid_argument for zero gravity.
EnergyReport escape_energy(const Scene& scene, const EnergyOptions& options = {});

}  // namespace cagecheck
