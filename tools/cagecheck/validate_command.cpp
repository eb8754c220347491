// `cagecheck validate`: an escape witness file checked again by the independent validator.
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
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
  std::string flatten_tolerance;
};

// The scene a witness is checked against: for curved outlines their outer polygons at the
// tolerance (default: the file's default), which hold the curves, so a path clear of them is a
// path of the curved object. Empty with `problem` when the tolerance is not a positive number
// or gives no polygons.
std::optional<Scene> checked_scene(const ValidateArgs& args, std::string& problem) {
  std::optional<Rational> tolerance;
  if (!flatten_tolerance(args.flatten_tolerance, tolerance, problem)) return std::nullopt;
  const CurvedScene curved = load_curved_scene_file(args.scene);
  if (!tolerance || !curved.has_curves()) return curved.scene;
  const auto flat = flatten(curved, *tolerance);
  if (const auto* p = std::get_if<FlattenProblem>(&flat)) {
    problem = p->element + ": " + p->message;
    return std::nullopt;
  }
  return std::get<FlattenedScene>(flat).outer;
}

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
  std::string problem;
  const std::optional<Scene> checked = checked_scene(args, problem);
  if (!checked) {
    std::cerr << "cagecheck validate: " << problem << "\n";
    return kExitUsage;
  }
  const Scene& scene = *checked;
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
  cmd->add_option("--flatten-tolerance", args->flatten_tolerance,
                  "Curved outlines: check against their outer polygons at this tolerance (the "
                  "one verify used; default a thousandth of the object's size)");
  return {cmd, [args] { return run_validate(*args); }};
}

}  // namespace cagecheck::cli
