// The certified verifier (docs/theory.md, "Over every orientation"): arcs covering the circle,
// conservative outer and inner slices per arc, the graph of components across neighbouring arcs,
// closure and escape proofs, adaptive refinement. Internal; reached through cagecheck::verify.
#pragma once

#include "slice/deadline.hpp"

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/closure/verify_options.hpp>

#include <chrono>
#include <string>

namespace cagecheck::detail {

/// The reason of a run that paused at `arcs` (VerifyOptions::contact_turn_arcs) for a first turn:
/// its start touches and cannot translate away.
std::string contact_pause_reason(int arcs);

/// Runs the certified mode. `threshold` is the one in force (empty: infinity). The scene is
/// valid and the object does not penetrate anything at its pose.
VerifyReport verify_certified(const Scene& scene, const VerifyOptions& options,
                              const std::optional<Rational>& threshold,
                              std::chrono::steady_clock::time_point started);

}  // namespace cagecheck::detail
