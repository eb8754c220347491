// Object closure for curved outlines (docs/theory.md, "Curved outlines"): verify on inner
// polygons for a cage, on outer polygons for an escape.
#pragma once

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/scene/curved_scene.hpp>

#include <optional>

namespace cagecheck {

/// Verify of a curved scene at a flattening tolerance (default: default_flatten_tolerance). The
/// inner polygons are verified first: caged, immobilized or invalid there holds for the curves.
/// An escape there whose witness the validator accepts for the outer polygons too holds for the
/// curves; otherwise the outer polygons are verified: escapes there holds for the curves (the
/// witness is a path of the outer polygons, which lie around the curves). Anything else is
/// undecided with both answers in the reason. A scene without curves is verified as it is. The time
/// limit is for the whole call.
VerifyReport verify_curved(const CurvedScene& scene, const VerifyOptions& options = {},
                           const std::optional<Rational>& tolerance = std::nullopt);

}  // namespace cagecheck
