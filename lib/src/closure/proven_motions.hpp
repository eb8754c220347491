// The motions an object is proven to make, without proving it caged: the lower bounds of a cage
// proven for a smaller object that it contains (curved outlines: the outer polygons' motions
// are the curves' own; docs/theory.md, "Curved outlines", Bounds). Internal; defined beside
// verify() in verify.cpp, whose frame and checks it shares.
#pragma once

#include "closure/certified_verifier.hpp"

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <string>

namespace cagecheck::detail {

/// What proven_motions found: the lower bounds (`max_displacement_lower`, `orientations_lower`)
/// in the scene's own units, or why there are none.
struct ProvenMotions {
  std::optional<CageBounds> bounds;
  std::string none_because;
};

/// The certified inner graph's motions of `scene` at `options.start_arcs` (MotionSearch's
/// window half-width in the scene's units). None where the object overlaps something at its
/// pose, or a limit ended the search; no motion at all where the touching robots immobilize it.
ProvenMotions proven_motions(const Scene& scene, const VerifyOptions& options,
                             const MotionSearch& search);

}  // namespace cagecheck::detail
