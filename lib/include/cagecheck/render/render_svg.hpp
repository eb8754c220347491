// Pictures of scenes, slices, proofs and escape paths (docs/rendering.md): an SVG of the world
// beside one configuration-space slice, and a self-contained HTML report of a verdict.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// Options of `render`; each maps to one CLI flag (docs/cli.md).
struct PictureOptions {
  int disc_vertices = 96;            ///< corners of the robots' inscribed polygons in the slice
  double panel_pixels = 460;         ///< width and height of each of the two panels
  std::vector<std::string> caption;  ///< extra lines under the title (e.g. both verdicts)
  /// Drawn in the world view when given: the reference point's path and the object's last pose.
  std::optional<EscapeWitness> witness;
  /// With a witness: one of its poses drawn too, outlined, with `highlight_label` beside it
  /// (energy's highest pose).
  std::optional<std::size_t> highlight_pose;
  std::string highlight_label;
  /// Drawn as dashed circles in the world view: the robots as the file places them, beside a
  /// shrunk or perturbed copy (margin's pictures).
  std::vector<Robot> outlines;
  /// Put before every id in the picture, so that several pictures can share one HTML page.
  std::string id_prefix;
};

/// The world (object at `rotation` about its reference point, robots, obstacles, reference
/// point) beside the slice at `rotation` (C-obstacles, the reference point's free component,
/// its farthest point, the threshold circle), each with a scale bar, and a legend.
std::string render_svg(const Scene& scene, const ExactRotation& rotation,
                       const PictureOptions& options = {});

}  // namespace cagecheck
