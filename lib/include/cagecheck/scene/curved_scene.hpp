// A scene whose object or obstacles have curved outlines, and the two polygonal scenes that
// decide it: cage proofs use the inner polygons, escape proofs the outer ones (docs/theory.md,
// "Curved outlines").
#pragma once

#include <cagecheck/geometry/curved_region.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <variant>
#include <vector>

namespace cagecheck {

/// A scene with curved outlines. `scene` holds everything else (robots, threshold, reference
/// point, name) and, for an object or obstacle given by a curve, its outer polygon at the
/// default tolerance (what range checks and the default reference point used when the file was
/// read); `object` and `obstacles[i]` hold the curves themselves.
struct CurvedScene {
  Scene scene;
  std::optional<CurvedRegion> object;
  std::vector<std::optional<CurvedRegion>> obstacles;  ///< one per scene.obstacles entry
  std::optional<Rational> flatten_tolerance;  ///< the file's `flatten_tolerance`, if it gives one

  bool has_curves() const;
};

/// The polygonal scenes of a curved one at a tolerance: `inner` with the object and every curved
/// obstacle replaced by inner polygons (its free space holds the true one: a cage of it is a
/// cage of the curved scene), `outer` by outer polygons (its free space lies in the true one: an
/// escape of it is an escape).
struct FlattenedScene {
  Scene inner;
  Scene outer;
  Rational tolerance;
  std::size_t pieces = 0;  ///< curve pieces over all curves
};

/// Why a curved scene has no polygons at the tolerance (which curve, and why).
struct FlattenProblem {
  std::string element;  ///< `object` or `obstacles[2]`
  std::string message;
};

/// The default flattening tolerance: the scene's own `flatten_tolerance`, else a thousandth of
/// the object's size, the larger side of the bounding box of points enclosing it (its control
/// points or vertices), which is within a factor sqrt(2) of its diameter.
Rational default_flatten_tolerance(const CurvedScene& scene);

std::variant<FlattenedScene, FlattenProblem> flatten(const CurvedScene& scene,
                                                     const Rational& tolerance);

}  // namespace cagecheck
