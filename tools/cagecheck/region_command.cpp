// `cagecheck region`: where one robot may stand, the others fixed, for the object to stay caged:
// a certified caging region (docs/theory.md, "Caging region of one robot").
#include "batch.hpp"
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/region_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/render/region_picture.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct RegionArgs {
  std::string scene;
  std::size_t robot = 0;
  bool all = false;
  int jobs = 0;
  std::string box;
  std::string resolution;
  RegionOptions options;
  bool json = false;
  bool decentral = false;
  DecentralOptions decentral_options;
  std::string svg;
  std::string output;
};

// The region on `jobs` worker processes, a level of the quadtree at a time: each level's cells
// are classified anywhere and recorded in their order, so the report is the sequential one
// (RegionRun). The budget is looked at before each cell, in the workers too (RegionRun::classify):
// the cells left when it is spent are undecided. Empty when Ctrl-C stopped it.
std::optional<RegionReport> region_on_workers(const Scene& scene, const RegionOptions& options,
                                              int jobs) {
  RegionRun run(scene, options);
  for (std::vector<RegionCellTask> level = run.next_level(); !level.empty();
       level = run.next_level()) {
    if (run.out_of_time()) {
      run.give_up(level, kBudgetReason);
      break;
    }
    std::vector<std::optional<RegionCellOutcome>> outcomes(level.size());
    run_batch(
        level.size(), jobs,
        [&](std::size_t i) { return region_outcome_json(run.classify(level[i])); },
        [&](std::size_t i, const std::string& line) {
          outcomes[i] = region_outcome_from_json(line);
        },
        "cells");
    if (batch_interrupted()) return std::nullopt;
    for (std::size_t i = 0; i < level.size(); ++i) run.record(level[i], *outcomes[i]);
  }
  return run.finish();
}

// `--all`'s picture of robot k: FILE.svg becomes FILE-k.svg.
std::string picture_of(const std::string& path, std::size_t k) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(k) + p.extension().string()))
      .string();
}

int run_region(RegionArgs args) {
  std::string problem;
  if (!args.box.empty() && !(args.options.box = parse_region_box(args.box, problem))) {
    std::cerr << "cagecheck region: " << problem << "\n";
    return kExitUsage;
  }
  if (!args.resolution.empty()) {
    const ParsedNumber n = parse_exact_number(args.resolution);
    if (!n.value || *n.value <= 0) {
      std::cerr << "cagecheck region: --resolution: expected a positive number, found '"
                << args.resolution << "'\n";
      return kExitUsage;
    }
    args.options.resolution = *n.value;
  }
  check_output_files({args.svg, args.output}, {args.scene});
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  warn_unless_extension(args.svg, ".svg", "SVG");
  const Scene scene = load_scene_file(args.scene);
  if (!args.all && args.robot >= scene.robots.size()) {
    std::cerr << "cagecheck region: --robot " << args.robot << ": the scene has "
              << scene.robots.size() << " robots (robots[0] to robots[" << scene.robots.size() - 1
              << "])\n";
    return kExitUsage;
  }
  if (args.decentral) args.options.decentral = args.decentral_options;
  std::vector<std::size_t> robots{args.robot};
  if (args.all) {
    robots.clear();
    for (std::size_t i = 0; i < scene.robots.size(); ++i) robots.push_back(i);
  }
  std::vector<RegionReport> reports;
  for (const std::size_t k : robots) {
    args.options.robot = k;
    std::optional<RegionReport> r = region_on_workers(scene, args.options, args.jobs);
    if (!r) {
      std::cerr << "cagecheck region: interrupted; nothing written\n";
      return kExitInterrupted;
    }
    reports.push_back(std::move(*r));
    if (reports.back().without == Verdict::Invalid) {
      std::cerr << "error: " << args.scene
                << ": the object overlaps another robot or an obstacle at its pose, without "
                << "robots[" << k << "] too: no placement of it makes a valid scene "
                << "(cagecheck check " << args.scene << " says where)\n";
      return kExitInvalidInput;
    }
  }
  for (const RegionReport& r : reports) {
    if (!args.svg.empty())
      write_file_atomically(args.all ? picture_of(args.svg, r.robot) : args.svg,
                            region_svg(scene, r));
  }
  std::string text = "scene            " + scene.source + "\n";
  for (const RegionReport& r : reports) text += region_report_text(r, scene);
  write_or_print(
      args.json ? (args.all ? regions_report_json(reports) : region_report_json(reports.front()))
                : text,
      args.output);
  return kExitOk;
}

}  // namespace

Command add_region_command(CLI::App& app) {
  auto args = std::make_shared<RegionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "region",
      "Where one robot may stand, the others fixed, for the object to stay caged: a certified "
      "caging region (docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  CLI::Option* robot =
      cmd->add_option("--robot", args->robot, "The robot whose region is computed (its index)");
  CLI::Option* all =
      cmd->add_flag("--all", args->all,
                    "Every robot's region, each with the others fixed (--svg FILE.svg writes "
                    "FILE-K.svg for robot K)");
  robot->excludes(all);
  cmd->callback([robot, all] {
    if (robot->count() + all->count() == 0) throw CLI::RequiredError("--robot K or --all");
  });
  cmd->add_option("--box", args->box,
                  "x0,y0,x1,y1: the part of the plane cut into cells (default: the square beyond "
                  "which every placement answers as the scene without the robot)");
  cmd->add_option("--resolution", args->resolution,
                  "Cells this small are not split again (default: 1% of the object's diameter)");
  cmd->add_option("--time-limit", args->options.verify.time_limit,
                  "verify's time limit per cell (seconds)")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("--max-arcs", args->options.verify.max_arcs, "verify's arc limit per cell")
      ->capture_default_str()
      ->check(in_range(4, 1 << 22));
  cmd->add_option("--budget", args->options.time_budget, "Seconds for the whole region")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("--jobs", args->jobs,
                  "Worker processes (default: all cores); the report is the same whatever the "
                  "number");
  cmd->add_flag("--decentral", args->decentral,
                "Also the paper's decentralized test on the same map: where it says closed, and "
                "where it disagrees with the proven cells");
  add_variant_option(cmd, args->decentral_options.variant,
                     "--decentral's variant: sampled or min-width");
  cmd->add_option("--dtheta", args->decentral_options.dtheta_degrees,
                  "--decentral's sample spacing (degrees)")
      ->capture_default_str()
      ->check(in_range(0.01, 90.0));
  cmd->add_option("--svg", args->svg,
                  "Also draw the region: the world with the cells coloured by class");
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_region(*args); }};
}

}  // namespace cagecheck::cli
