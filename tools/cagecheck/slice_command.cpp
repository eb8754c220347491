// `cagecheck slice`: the exact free space of the reference point at one orientation.
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/slice_report.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct SliceArgs {
  std::string scene;
  std::string theta = "0";
  bool json = false;
  double angle_tolerance = 1e-9;
  SliceOptions options;
  std::string output;
};

int run_slice(const SliceArgs& args) {
  const ParsedNumber theta = parse_exact_number(args.theta);
  if (!theta.value) {
    std::cerr << "cagecheck slice: --theta: " << theta.problem << "\n";
    return kExitUsage;
  }
  check_output_files({args.output}, {args.scene});
  const Scene scene = load_scene_file(args.scene);
  // Degrees to radians: the target is only an aim; the rotation actually used is exact and its
  // angle is bounded rigorously in the report.
  const double radians = std::remainder(to_double(*theta.value), 360.0) * M_PI / 180.0;
  const SliceReport report = compute_slice_near(scene, *theta.value == 0 ? 0.0 : radians,
                                                args.angle_tolerance, args.options);
  write_or_print(args.json ? slice_report_json(report)
                           : "scene            " + scene.source + "\n" + slice_report_text(report),
                 args.output);
  return kExitOk;
}

}  // namespace

Command add_slice_command(CLI::App& app) {
  auto args = std::make_shared<SliceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "slice", "Exact free space of the reference point at one orientation (docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  cmd->add_option("--theta", args->theta,
                  "Orientation in degrees relative to the file's pose (exact text: 30, 12.5, 1/3)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("--angle-tolerance", args->angle_tolerance,
                  "Largest distance in radians between the requested and the exact rotation")
      ->capture_default_str()
      ->check(in_range(1e-15, 0.1));
  cmd->add_option("--disc-vertices", args->options.disc_vertices,
                  "Corners of the first disc polygons")
      ->capture_default_str()
      ->check(in_range(4, 1 << 16));
  cmd->add_option("--max-disc-vertices", args->options.max_disc_vertices,
                  "Refinement of the disc polygons stops at this many corners")
      ->capture_default_str()
      ->check(in_range(4, 1 << 16));
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_slice(*args); }};
}

}  // namespace cagecheck::cli
