// `cagecheck decentral`: the paper's decentralized neighbour-pair test (a claim, not a proof).
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/decentral_report.hpp>
#include <cagecheck/io/scene_file.hpp>

#include <memory>

namespace cagecheck::cli {
namespace {

struct DecentralArgs {
  std::string scene;
  DecentralOptions options;
  bool json = false;
  std::string output;
};

int run_decentral(const DecentralArgs& args) {
  check_output_files({args.output}, {args.scene});
  const Scene scene = load_scene_file(args.scene);
  const DecentralReport report = decentralized_test(scene, args.options);
  write_or_print(args.json
                     ? decentral_report_json(report)
                     : "scene               " + scene.source + "\n" + decentral_report_text(report),
                 args.output);
  return report.closed ? kExitOk : 1;
}

}  // namespace

Command add_decentral_command(CLI::App& app) {
  auto args = std::make_shared<DecentralArgs>();
  CLI::App* cmd = app.add_subcommand(
      "decentral", "The paper's decentralized neighbour-pair test (not a proof; docs/theory.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON)")->required();
  add_variant_option(cmd, args->options.variant,
                     "sampled (every --dtheta) or min-width (gap rule)");
  cmd->add_option("--dtheta", args->options.dtheta_degrees, "Sample spacing in degrees")
      ->capture_default_str()
      ->check(in_range(0.01, 90.0));
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("-o,--output", args->output, "Write the report to this file instead of stdout");
  return {cmd, [args] { return run_decentral(*args); }};
}

}  // namespace cagecheck::cli
