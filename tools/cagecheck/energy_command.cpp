// `cagecheck energy`: how much energy the object needs to escape under gravity, as a certified
// bracket (docs/theory.md, "Escape energy").
#include "command.hpp"
#include "exit_codes.hpp"
#include "gravity_option.hpp"
#include "output_file.hpp"
#include "search_options.hpp"

#include <cagecheck/io/energy_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/witness_file.hpp>
#include <cagecheck/render/quality_pictures.hpp>

#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct EnergyArgs {
  std::string scene;
  std::string gravity = "0,-1";
  std::string mass;
  EnergyOptions options;
  bool json = false;
  std::string witness;
  std::string svg;
  std::string output;
};

int run_energy(EnergyArgs args) {
  std::string problem;
  const std::optional<Point2> g = parse_gravity_option(args.gravity, problem);
  std::optional<Rational> mass;
  if (g && !args.mass.empty()) mass = parse_mass_option(args.mass, problem);
  if (!g || (!args.mass.empty() && !mass)) {
    std::cerr << "cagecheck energy: " << problem << "\n";
    return kExitUsage;
  }
  args.options.gravity = *g;
  check_output_files({args.witness, args.svg, args.output}, {args.scene});
  warn_unless_extension(args.svg, ".svg", "SVG");
  const Scene scene = load_scene_file(args.scene);
  const EnergyReport report = escape_energy(scene, args.options);
  if (!args.witness.empty() && report.witness)
    write_file_atomically(args.witness, witness_json(*report.witness));
  if (!args.svg.empty() && report.witness)
    write_file_atomically(args.svg, energy_escape_svg(scene, report));
  write_or_print(args.json
                     ? energy_report_json(report, mass)
                     : "scene            " + scene.source + "\n" + energy_report_text(report, mass),
                 args.output);
  if (report.infinite || report.zero || (report.lower && report.upper)) return kExitOk;
  return report.verdict == Verdict::Invalid ? kExitInvalidInput : 3;
}

}  // namespace

Command add_energy_command(CLI::App& app) {
  auto args = std::make_shared<EnergyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "energy",
      "How much energy the object needs to escape under gravity: a certified bracket "
      "(docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  cmd->add_option("--gravity", args->gravity,
                  "The gravity vector GX,GY (exact numbers; its length scales the energies)")
      ->capture_default_str();
  cmd->add_option("--mass", args->mass, "The object's mass, to print energies in joules");
  EnergyOptions& e = args->options;
  add_search_options(cmd, {e.tolerance, e.steps, e.verify, e.time_budget,
                           "Stop when the bracket is this narrow, relative to its upper end",
                           "At most this many bisection steps", "ceiling tried", "ceiling"});
  cmd->add_option("--witness", args->witness,
                  "Write the escape that gives the upper bound as a witness file (its scene is "
                  "the file's, with the reference point at the center of mass)");
  cmd->add_option("--svg", args->svg,
                  "Draw that escape, its highest pose outlined, as SVG (when there is one)");
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_energy(*args); }};
}

}  // namespace cagecheck::cli
