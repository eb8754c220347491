// `cagecheck verify`: is the object caged? Certified over every orientation (or the paper's
// sampled test with --mode sampled).
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "verify_option_set.hpp"

#include <cagecheck/closure/curved_verify.hpp>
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
  std::string flatten_tolerance;
};

int run_verify(VerifyArgs args) {
  if (std::string problem; !resolve_threshold(args.threshold, args.options, problem)) {
    std::cerr << "cagecheck verify: " << problem << "\n";
    return kExitUsage;
  }
  std::optional<Rational> tolerance;
  if (std::string problem; !flatten_tolerance(args.flatten_tolerance, tolerance, problem)) {
    std::cerr << "cagecheck verify: " << problem << "\n";
    return kExitUsage;
  }
  check_output_files({args.witness, args.output}, {args.scene});
  const CurvedScene curved = load_curved_scene_file(args.scene);
  const Scene& scene = curved.scene;
  const VerifyReport report = verify_curved(curved, args.options, tolerance);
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
  // What the object overlaps, where the file puts it (the report names the elements only).
  for (const Penetration& p : report.penetrations) {
    const auto place = scene_element_place(args.scene, p.element);
    std::cerr << "error: "
              << SceneError(args.scene, place ? place->first : 0, place ? place->second : 0,
                            p.element, "overlaps the object at its pose (touching is allowed)")
                     .what()
              << "\n";
  }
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
  add_verify_options(cmd, o, args->threshold);
  add_jobs_option(cmd, o.jobs);
  cmd->add_option("--witness", args->witness,
                  "Write the escape witness (exact) to this file (of the outer polygons, for a "
                  "curved outline)");
  cmd->add_option("--flatten-tolerance", args->flatten_tolerance,
                  "Curved outlines: the inner and outer polygons' distance from the curves at "
                  "most (exact number; default a thousandth of the object's size)");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_verify(*args); }};
}

}  // namespace cagecheck::cli
