// `cagecheck verify`: is the object caged? Certified over every orientation (or the paper's
// sampled test with --mode sampled).
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "output_file.hpp"
#include "threshold_option.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/io/witness_file.hpp>

#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct VerifyArgs {
  std::string scene;
  bool json = false;
  std::string threshold;
  VerifyOptions options;
  std::string witness;
  std::string output;
};

int run_verify(VerifyArgs args) {
  if (!args.threshold.empty()) {
    std::string problem;
    args.options.threshold = parse_threshold_option(args.threshold, problem);
    if (!args.options.threshold) {
      std::cerr << "cagecheck verify: " << problem << "\n";
      return kExitUsage;
    }
  }
  for (const std::string& path : {args.witness, args.output}) {
    if (!path.empty()) check_output_file(path);
  }
  const Scene scene = load_scene_file(args.scene);
  const VerifyReport report = verify(scene, args.options);
  // A witness that cannot be written is an error, but the verdict is still reported.
  std::optional<OutputError> witness_failure;
  if (!args.witness.empty()) {
    if (report.witness) {
      try {
        write_file_atomically(args.witness, witness_json(*report.witness));
      } catch (const OutputError& e) {
        witness_failure = e;
      }
    } else {
      std::cerr << "cagecheck verify: no witness to write (verdict " << verdict_name(report.verdict)
                << ")\n";
    }
  }
  write_or_print(args.json ? verify_report_json(report)
                           : "scene            " + scene.source + "\n" + verify_report_text(report),
                 args.output);
  if (witness_failure) throw *witness_failure;
  return verdict_exit_code(report.verdict);
}

}  // namespace

Command add_verify_command(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  VerifyOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "verify", "Is the object caged? Certified over every orientation (docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("--threshold", args->threshold,
                  "Escape distance d (overrides the scene's; inf for infinity)");
  add_mode_option(cmd, o.mode, "certified (proofs) or sampled (the paper's Prop. 2 at samples)");
  cmd->add_option("--slices", o.slices, "Sampled mode: number of sample orientations")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--initial-arcs", o.initial_arcs, "Certified mode: arcs of the first partition")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 20));
  cmd->add_option("--max-arcs", o.max_arcs, "Certified mode: refinement stops at this many arcs")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 22));
  cmd->add_option("--time-limit", o.time_limit, "Seconds before answering undecided")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--disc-vertices", o.disc_vertices, "Corners of the first disc polygons")
      ->capture_default_str()
      ->check(CLI::Range(8, 1 << 16));
  cmd->add_option("--max-disc-vertices", o.max_disc_vertices,
                  "Disc polygons are refined up to this")
      ->capture_default_str()
      ->check(CLI::Range(8, 1 << 16));
  o.bounds_tolerance = 0.05;
  cmd->add_option("--bounds-tolerance", o.bounds_tolerance,
                  "Certified mode, caged: refine until each pair of bounds (displacement, "
                  "orientations) is this close, relative to its upper end (1: as the proof left "
                  "them)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--witness", args->witness, "Write the escape witness (exact) to this file");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_verify(*args); }};
}

}  // namespace cagecheck::cli
