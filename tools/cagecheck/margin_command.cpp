// `cagecheck margin`: how far the robots may drift before the object gets out, as a certified
// bracket (docs/theory.md, "How good is a cage: the robustness margin").
#include "command.hpp"
#include "exit_codes.hpp"
#include "output_file.hpp"
#include "search_options.hpp"

#include <cagecheck/io/margin_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/render/quality_pictures.hpp>
#include <cagecheck/scene/generate.hpp>

#include <memory>

namespace cagecheck::cli {
namespace {

struct MarginArgs {
  std::string scene;
  MarginOptions options;
  bool json = false;
  std::string breaking;
  std::string svg_lower;
  std::string svg_breaking;
  std::string output;
};

// The pictures: the scene shrunk by the lower bound (proven caged) and the breaking
// perturbation with its escape.
void write_pictures(const MarginArgs& args, const Scene& scene, const MarginReport& report) {
  if (!args.svg_lower.empty() && report.lower)
    write_file_atomically(args.svg_lower, margin_lower_svg(scene, report));
  if (!args.svg_breaking.empty() && report.breaking)
    write_file_atomically(args.svg_breaking, margin_breaking_svg(scene, report));
}

int run_margin(const MarginArgs& args) {
  check_output_files({args.breaking, args.svg_lower, args.svg_breaking, args.output}, {args.scene});
  warn_unless_extension(args.svg_lower, ".svg", "SVG");
  warn_unless_extension(args.svg_breaking, ".svg", "SVG");
  const Scene scene = load_scene_file(args.scene);
  const MarginReport report = robustness_margin(scene, args.options);
  if (!args.breaking.empty() && report.breaking) {
    write_file_atomically(
        args.breaking, "# a perturbation of " + scene.source +
                           " with every robot moved by at most " + to_string(*report.upper) +
                           " that escapes (cagecheck margin)\n" + scene_to_yaml(*report.breaking));
  }
  write_pictures(args, scene, report);
  write_or_print(args.json ? margin_report_json(report, scene)
                           : "scene            " + scene.source + "\n" + margin_report_text(report),
                 args.output);
  if (report.lower) return kExitOk;
  // An escape is the scene's own verdict; its clearance is extra (exit 1 either way).
  return report.verdict == Verdict::Escapes ? 1 : 3;
}

}  // namespace

Command add_margin_command(CLI::App& app) {
  auto args = std::make_shared<MarginArgs>();
  CLI::App* cmd = app.add_subcommand("margin",
                                     "How far the robots may drift before the object gets out: a "
                                     "certified bracket (docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  MarginOptions& m = args->options;
  add_search_options(cmd,
                     {m.tolerance, m.steps, m.verify, m.time_budget,
                      "Stop each bisection when its bracket is this narrow, relative to its "
                      "upper end",
                      "At most this many bisection steps per bound", "scene tried", "scene tried"});
  cmd->add_flag("--obstacles", args->options.obstacles,
                "Obstacles may be off by the margin too (the lower bound erodes them by it)");
  cmd->add_flag("--per-robot", args->options.per_robot,
                "Also each robot: is it essential (verdict without it), and its own margin");
  cmd->add_option("--breaking", args->breaking,
                  "Write the breaking perturbation, when found, as a scene file");
  cmd->add_option("--svg-lower", args->svg_lower,
                  "Draw the scene shrunk by the lower bound (proven caged) as SVG");
  cmd->add_option("--svg-breaking", args->svg_breaking,
                  "Draw the breaking perturbation and its escape as SVG, when found");
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_margin(*args); }};
}

}  // namespace cagecheck::cli
