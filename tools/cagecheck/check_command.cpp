// `cagecheck check`: a scene file read and validated, with everything verify would refuse it for.
#include "command.hpp"
#include "exit_codes.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>

#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

int run_check(const std::string& path) {
  // Every problem the reader can find, in the file's order, then everything verify would refuse
  // the scene for, each with its place.
  const std::vector<SceneError> problems = scene_file_problems(path);
  if (!problems.empty()) {
    for (const SceneError& p : problems) std::cerr << "error: " << p.what() << "\n";
    return kExitInvalidInput;
  }
  const CurvedScene curved = load_curved_scene_file(path);
  const Scene& scene = curved.scene;
  std::cout << path << ": valid scene: object with ";
  if (curved.object) {
    std::cout << "a curved outline of " << curved.object->curves.size() << " closed curve(s)";
  } else {
    std::cout << scene.object.outer.size() << " vertices and " << scene.object.holes.size()
              << " hole(s)";
  }
  std::cout << ", " << scene.robots.size() << " robot(s), " << scene.obstacles.size()
            << " obstacle(s), threshold "
            << (scene.threshold ? to_string(*scene.threshold) : std::string("inf")) << "\n";
  return kExitOk;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check", "Read and validate a scene file");
  cmd->add_option("scene", *path, "Scene file (YAML or JSON)")->required();
  return {cmd, [path] { return run_check(*path); }};
}

}  // namespace cagecheck::cli
