// `cagecheck render` and `cagecheck report` (docs/cli.md, docs/rendering.md).
#pragma once

#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/render/render_svg.hpp>
#include <cagecheck/render/html_report.hpp>
#include <cagecheck/closure/verify.hpp>

#include <string>

namespace cagecheck::cli {

struct RenderArgs {
  std::string scene;
  int frame = -1;  ///< >= 0: `scene` is a trajectory file, draw this frame
  std::string theta = "0";
  double angle_tolerance = 1e-9;
  PictureOptions options;
  std::string output;
};

struct ReportArgs {
  std::string scene;
  VerifyOptions verify;
  DecentralOptions decentral;
  std::string variant = "sampled";
  HtmlReportOptions options;
  std::string output;
};

/// Returns the process exit code (0, or 64 for a bad --theta).
int run_render(const RenderArgs& args);
/// Returns the verdict's exit code (docs/cli.md); the page is written whatever the verdict.
int run_report(ReportArgs args);

}  // namespace cagecheck::cli
