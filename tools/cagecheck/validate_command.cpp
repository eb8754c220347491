// `cagecheck validate`: an escape witness file checked again by the independent validator.
#include "command.hpp"
#include "exit_codes.hpp"
#include "threshold_option.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/witness_file.hpp>

#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct ValidateArgs {
  std::string scene;
  std::string witness;
  std::string threshold;
};

int run_validate(const ValidateArgs& args) {
  std::optional<Threshold> given;
  if (!args.threshold.empty()) {
    std::string problem;
    given = parse_threshold_option(args.threshold, problem);
    if (!given) {
      std::cerr << "cagecheck validate: " << problem << "\n";
      return kExitUsage;
    }
  }
  const Scene scene = load_scene_file(args.scene);
  const EscapeWitness witness = load_witness_file(args.witness);
  std::optional<Rational> d = scene.threshold;
  if (given) d = given->distance;
  const WitnessCheck check = validate_witness(scene, witness, d);
  if (check.valid) {
    std::cout << "valid: the witness is a collision-free escape (" << witness.poses.size()
              << " poses)\n";
    return kExitOk;
  }
  std::cout << "rejected: " << check.problem << "\n";
  return 1;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd =
      app.add_subcommand("validate", "Check an escape witness file with the independent validator");
  cmd->add_option("scene", args->scene, "Scene file")->required();
  cmd->add_option("witness", args->witness, "Witness file written by verify --witness")->required();
  cmd->add_option("--threshold", args->threshold,
                  "Escape distance d (overrides the scene's; inf for infinity)");
  return {cmd, [args] { return run_validate(*args); }};
}

}  // namespace cagecheck::cli
