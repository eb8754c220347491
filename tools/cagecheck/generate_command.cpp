// `cagecheck generate`: seeded, reproducible scenes of a family (docs/generator.md).
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/scene/generate.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct GenerateArgs {
  std::string family;
  std::string out;
  std::uint64_t seed = 1;
  std::uint64_t count = 10;
  std::uint64_t first = 0;
};

int run_generate(const GenerateArgs& args) {
  make_output_directory(args.out);
  const auto& families = generator_families();
  for (std::uint64_t i = args.first; i < args.first + args.count; ++i) {
    const std::string family = args.family == "all" ? families[i % families.size()] : args.family;
    char name[64];
    std::snprintf(name, sizeof name, "%s-%llu-%05llu.yaml", family.c_str(),
                  static_cast<unsigned long long>(args.seed), static_cast<unsigned long long>(i));
    write_file_atomically((std::filesystem::path(args.out) / name).string(),
                          scene_to_yaml(generate_scene(family, args.seed, i)));
  }
  std::cout << "wrote " << args.count << " scene(s) to " << args.out << "\n";
  return kExitOk;
}

}  // namespace

Command add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "Write seeded, reproducible scenes of a family (docs/generator.md)");
  std::vector<std::string> family_names = generator_families();
  family_names.push_back("all");
  cmd->add_option("--family", args->family,
                  "ring, star, nonconvex, holed, mixed, obstacles, thin, or all")
      ->required()
      ->check(one_of(family_names));
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--count", args->count, "Number of scenes")
      ->capture_default_str()
      ->check(in_range(1, 10000000));
  cmd->add_option("--first", args->first,
                  "Index of the first scene (as a property or crosscheck names it)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Directory for the scene files (created if missing)")
      ->required();
  return {cmd, [args] { return run_generate(*args); }};
}

}  // namespace cagecheck::cli
