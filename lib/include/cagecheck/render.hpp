// Pictures of scenes, slices, proofs and escape paths (docs/rendering.md): an SVG of the world
// beside one configuration-space slice, and a self-contained HTML report of a verdict.
#pragma once

#include <cagecheck/decentralized.hpp>
#include <cagecheck/rotation.hpp>
#include <cagecheck/scene.hpp>
#include <cagecheck/verify.hpp>
#include <cagecheck/witness.hpp>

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
};

/// The world (object at `rotation` about its reference point, robots, obstacles, reference
/// point) beside the slice at `rotation` (C-obstacles, the reference point's free component,
/// its farthest point, the threshold circle), each with a scale bar, and a legend.
std::string render_svg(const Scene& scene, const ExactRotation& rotation,
                       const PictureOptions& options = {});

/// Options of `report`; each maps to one CLI flag (docs/cli.md).
struct HtmlReportOptions {
  int max_slices = 72;      ///< at most this many slider positions (arcs are subsampled evenly)
  int disc_vertices = 64;   ///< corners of the robots' inscribed polygons in the slices
  std::string scene_label;  ///< shown in the title (e.g. the file name)
};

/// One self-contained HTML page (no network, scripts inline) with the verdict and its evidence:
/// a slider over orientation showing each arc's slice, the escape witness animated (escapes),
/// the reachable orientations and displacement bounds (caged), and the decentralized test's
/// open orientations per neighbour pair as a strip chart.
std::string html_report(const Scene& scene, const VerifyReport& verdict,
                        const DecentralReport& decentral, const HtmlReportOptions& options = {});

}  // namespace cagecheck
