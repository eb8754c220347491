// How far the robots may drift before the object gets out: a certified bracket on the
// robustness margin of a cage (docs/theory.md, "How good is a cage: the robustness margin").
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <optional>
#include <string>

namespace cagecheck {

struct MarginOptions {
  /// Each verify's limits; its time limit is per verify (20 s by default, as crosscheck's).
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 20;
    return o;
  }();
  int steps = 10;              ///< bisection steps of the lower bound (the bracket's resolution)
  double time_budget = 600.0;  ///< seconds for the whole search; then the bracket found so far
};

/// What `margin` proves. `lower`: every robot radius reduced by it (robots no larger dropped)
/// leaves the object caged, so any motion of the robots keeping each centre within `lower` of
/// its place in the file keeps it caged. `upper`: a perturbation with every centre moved by at
/// most `upper` from which certified verify proves an escape (`breaking`, with `witness`).
struct MarginReport {
  Verdict verdict = Verdict::Undecided;  ///< verify on the scene itself
  std::optional<Rational> lower;         ///< empty when the scene itself is not proven caged
  VerifyReport lower_proof;              ///< the cage of the scene shrunk by `lower`
  std::optional<Rational> upper;         ///< empty: no breaking perturbation found
  std::optional<Scene> breaking;         ///< the perturbed scene that escapes
  std::optional<EscapeWitness> witness;  ///< its validated escape
  std::string note;                      ///< why a bound is missing, or what limited the search
  int verifies = 0;
  double seconds = 0.0;
};

/// The scene with every robot's radius reduced by `delta` (>= 0); robots of radius at most
/// `delta` are dropped.
Scene shrunk_robots(const Scene& scene, const Rational& delta);

/// The bracket [lower, upper] on the robustness margin of the scene's cage.
MarginReport robustness_margin(const Scene& scene, const MarginOptions& options = {});

}  // namespace cagecheck
