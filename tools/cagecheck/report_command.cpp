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
  std::string region;  // a robot's index, or "all"
  std::string region_resolution;
  std::string output;
};

// The robots of `--region`: one index, or every robot for "all"; empty with `problem` set when
// the text is neither (or names a robot the scene lacks).
std::optional<std::vector<std::size_t>> region_robots(const std::string& text, const Scene& scene,
                                                      std::string& problem) {
  std::vector<std::size_t> out;
  if (text == "all") {
    for (std::size_t i = 0; i < scene.robots.size(); ++i) out.push_back(i);
    return out;
  }
  std::size_t used = 0;
  unsigned long k = 0;
  try {
    k = std::stoul(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || text[0] == '-' || k >= scene.robots.size()) {
    problem = "--region " + text + ": expected all or a robot's index (0 to " +
              std::to_string(scene.robots.size()) + " - 1)";
    return std::nullopt;
  }
  return std::vector<std::size_t>{k};
}

// The quality sections asked for, each at its own command's defaults (`margin`, `energy`).
ReportQuality quality_measures(const ReportArgs& args, const Scene& scene,
                               const std::optional<Point2>& gravity,
                               const std::vector<std::size_t>& regions) {
  ReportQuality quality;
  for (const std::size_t k : regions) {
    RegionOptions o;  // `region`'s defaults
    o.robot = k;
    o.decentral = args.decentral;
    if (!args.region_resolution.empty())
      o.resolution = *parse_exact_number(args.region_resolution).value;
    quality.regions.push_back(caging_region(scene, o));
  }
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
  std::vector<std::size_t> regions;
  if (!args.region.empty()) {
    std::string problem;
    const auto robots = region_robots(args.region, scene, problem);
    if (!robots) {
      std::cerr << "cagecheck report: " << problem << "\n";
      return kExitUsage;
    }
    regions = *robots;
  }
  if (!args.region_resolution.empty()) {
    const ParsedNumber n = parse_exact_number(args.region_resolution);
    if (!n.value || *n.value <= 0) {
      std::cerr << "cagecheck report: --region-resolution: expected a positive number, found '"
                << args.region_resolution << "'\n";
      return kExitUsage;
    }
  }
  const VerifyReport verdict = cagecheck::verify(scene, args.verify);
  const DecentralReport decentral = decentralized_test(scene, args.decentral);
  const ReportQuality quality = quality_measures(args, scene, gravity, regions);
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
  cmd->add_option("--region", args->region,
                  "Add robot K's caging region (as `region --robot K --decentral` at its "
                  "defaults), or every robot's with all");
  cmd->add_option("--region-resolution", args->region_resolution,
                  "--region's resolution (default: 1% of the object's diameter)");
  cmd->add_option("-o,--output", args->output, "The HTML file to write")->required();
  return {cmd, [args] { return run_report(*args); }};
}

}  // namespace cagecheck::cli
