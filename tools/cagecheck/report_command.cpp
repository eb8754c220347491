// `cagecheck report`: verify, the decentralized test, and one self-contained HTML page of both
// (docs/rendering.md).
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "gravity_option.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/render/html_report.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct ReportArgs {
  std::string scene;
  VerifyOptions verify;
  DecentralOptions decentral;
  HtmlReportOptions options;
  bool margin = false;
  std::string gravity;
  std::string output;
};

// The quality sections asked for, each at its own command's defaults (`margin`, `energy`).
ReportQuality quality_measures(const ReportArgs& args, const Scene& scene,
                               const std::optional<Point2>& gravity) {
  ReportQuality quality;
  if (args.margin) quality.margin = robustness_margin(scene);
  if (gravity) {
    EnergyOptions e;
    e.gravity = *gravity;
    quality.energy = escape_energy(scene, e);
  }
  return quality;
}

int run_report(ReportArgs args) {
  std::optional<Point2> gravity;
  if (!args.gravity.empty()) {
    std::string problem;
    gravity = parse_gravity_option(args.gravity, problem);
    if (!gravity) {
      std::cerr << "cagecheck report: " << problem << "\n";
      return kExitUsage;
    }
  }
  check_output_files({args.output}, {args.scene});
  warn_unless_extension(args.output, ".html", "HTML");
  const Scene scene = load_scene_file(args.scene);
  const VerifyReport verdict = cagecheck::verify(scene, args.verify);
  const DecentralReport decentral = decentralized_test(scene, args.decentral);
  const ReportQuality quality = quality_measures(args, scene, gravity);
  if (args.options.scene_label.empty()) {
    args.options.scene_label = std::filesystem::path(args.scene).filename().string();
    if (!scene.name.empty())
      args.options.scene_label = scene.name + " (" + args.options.scene_label + ")";
  }
  try {
    write_file_atomically(args.output,
                          html_report(scene, verdict, decentral, args.options, quality));
  } catch (const OutputError&) {
    std::cerr << "verdict " << verdict_name(verdict.verdict) << " (the page was not written)\n";
    throw;
  }
  std::cerr << "wrote " << args.output << " (verdict " << verdict_name(verdict.verdict) << ")\n";
  return verdict_exit_code(verdict.verdict);
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report",
                                     "Verify, run the decentralized test, and write one "
                                     "self-contained HTML page (docs/rendering.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  cmd->add_option("--max-slices", args->options.max_slices,
                  "Slider positions at most (arcs are subsampled)")
      ->capture_default_str()
      ->check(in_range(2, 2000));
  cmd->add_option("--disc-vertices", args->options.disc_vertices,
                  "Corners of the robots' inscribed polygons")
      ->capture_default_str()
      ->check(in_range(4, 4096));
  cmd->add_option("--max-arcs", args->verify.max_arcs, "verify: refinement stops at this many arcs")
      ->capture_default_str()
      ->check(in_range(4, 1 << 22));
  cmd->add_option("--time-limit", args->verify.time_limit,
                  "verify: seconds before answering undecided")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  args->verify.bounds_tolerance = 0.05;
  cmd->add_option("--bounds-tolerance", args->verify.bounds_tolerance,
                  "verify: a cage's bounds refined until this close (1: as the proof left them)")
      ->capture_default_str()
      ->check(in_range(0.0, 1.0));
  add_variant_option(cmd, args->decentral.variant, "Decentralized variant: sampled or min-width");
  cmd->add_option("--dtheta", args->decentral.dtheta_degrees,
                  "Decentralized sample spacing (degrees)")
      ->capture_default_str()
      ->check(in_range(0.01, 90.0));
  cmd->add_flag("--margin", args->margin,
                "Add the robustness margin: its bracket, the shrunk scene and the breaking "
                "perturbation (as `margin` at its defaults)");
  cmd->add_option("--gravity", args->gravity,
                  "Add the escape energy under the gravity vector GX,GY (as `energy` at its "
                  "defaults)");
  cmd->add_option("-o,--output", args->output, "The HTML file to write")->required();
  return {cmd, [args] { return run_report(*args); }};
}

}  // namespace cagecheck::cli
