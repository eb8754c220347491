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

/// How proven_motions_certified searches: the inner graph (or the start slice alone), within a
/// box of this half-width about the start (0: whole slices), and a turn in place first.
struct MotionSearch {
  bool inner_graph = true;
  double window_half_width = 0;
  bool full_turn = false;
};

/// The motions of the object that the inner graph proves at `options.start_arcs` (and its disc
/// polygons), with no proof of a cage (docs/theory.md, "Curved outlines": bounds): the lower
/// bounds of a cage proven for a smaller object. Empty when a limit ended it; an inner graph
/// that reaches an escaping component contradicts that cage and is an internal error.
std::optional<CageBounds> proven_motions_certified(const Scene& scene, const VerifyOptions& options,
                                                   const std::optional<Rational>& threshold,
                                                   std::chrono::steady_clock::time_point started,
                                                   const MotionSearch& search);

}  // namespace cagecheck::detail
