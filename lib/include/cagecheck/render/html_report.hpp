// The self-contained HTML report (docs/rendering.md): verdict, decentralized test, and the
// slices to scroll through.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/quality/caging_region.hpp>
#include <cagecheck/quality/escape_energy.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <string>

namespace cagecheck {

/// Options of `report`; each maps to one CLI flag (docs/cli.md).
struct HtmlReportOptions {
  int max_slices = 72;      ///< at most this many slider positions (arcs are subsampled evenly)
  int disc_vertices = 64;   ///< corners of the robots' inscribed polygons in the slices
  std::string scene_label;  ///< shown in the title (e.g. the file name)
};

/// The quality measures a page shows when they were asked for (`report --margin`, `--gravity`):
/// each adds a section with its bracket and pictures.
struct ReportQuality {
  std::optional<MarginReport> margin;
  std::optional<EnergyReport> energy;
  std::vector<RegionReport> regions;  ///< `report --region K` or `all`: one section each
};

/// One self-contained HTML page (no network, scripts inline) with the verdict and its evidence:
/// a slider over orientation showing each arc's slice, the escape witness animated (escapes),
/// the reachable orientations and displacement bounds (caged), and the decentralized test's
/// open orientations per neighbour pair as a strip chart; then the quality sections asked for.
std::string html_report(const Scene& scene, const VerifyReport& verdict,
                        const DecentralReport& decentral, const HtmlReportOptions& options = {},
                        const ReportQuality& quality = {});

}  // namespace cagecheck
