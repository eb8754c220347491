// The cagecheck command line: parses arguments, calls the library, prints, and maps results to
// exit codes (docs/cli.md). It holds no geometry.
#include <cagecheck/cagecheck.hpp>

#include "output_file.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

namespace {

// Exit codes, documented in docs/cli.md.
constexpr int kExitOk = 0;
constexpr int kExitInvalidInput = 2;
constexpr int kExitUsage = 64;
constexpr int kExitInternal = 70;

struct SliceArgs {
  std::string scene;
  std::string theta = "0";
  bool json = false;
  double angle_tolerance = 1e-9;
  int disc_vertices = cagecheck::SliceOptions{}.disc_vertices;
  int max_disc_vertices = cagecheck::SliceOptions{}.max_disc_vertices;
  std::string output;
};

void emit(const std::string& text, const std::string& output) {
  if (output.empty()) {
    std::cout << text << std::flush;
  } else {
    cagecheck::cli::write_file_atomically(output, text);
  }
}

int run_slice(const SliceArgs& args) {
  const cagecheck::ParsedNumber theta = cagecheck::parse_exact_number(args.theta);
  if (!theta.value) {
    std::cerr << "cagecheck slice: --theta: " << theta.problem << "\n";
    return kExitUsage;
  }
  const cagecheck::Scene scene = cagecheck::load_scene_file(args.scene);
  cagecheck::SliceOptions options;
  options.disc_vertices = args.disc_vertices;
  options.max_disc_vertices = args.max_disc_vertices;
  // Degrees to radians: the target is only an aim; the rotation actually used is exact and its
  // angle is bounded rigorously in the report.
  const double radians = std::remainder(cagecheck::to_double(*theta.value), 360.0) * M_PI / 180.0;
  const cagecheck::SliceReport report = cagecheck::compute_slice_near(
      scene, *theta.value == 0 ? 0.0 : radians, args.angle_tolerance, options);
  emit(args.json ? cagecheck::slice_report_json(report)
                 : "scene            " + scene.source + "\n" + cagecheck::slice_report_text(report),
       args.output);
  return kExitOk;
}

int run_check(const std::string& path) {
  const cagecheck::Scene scene = cagecheck::load_scene_file(path);
  std::cout << path << ": valid scene: object with " << scene.object.outer.size() << " vertices and "
            << scene.object.holes.size() << " hole(s), " << scene.robots.size() << " robot(s), "
            << scene.obstacles.size() << " obstacle(s), threshold "
            << (scene.threshold ? cagecheck::to_string(*scene.threshold) : std::string("inf")) << "\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cagecheck: exact verification of object closure (caging) by disc robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cagecheck 0.1.0");

  SliceArgs slice;
  CLI::App* slice_cmd = app.add_subcommand(
      "slice", "Exact free space of the reference point at one orientation (DESIGN.md section 3)");
  slice_cmd->add_option("scene", slice.scene, "Scene file (YAML or JSON)")->required();
  slice_cmd->add_option("--theta", slice.theta,
                        "Orientation in degrees relative to the file's pose (exact text: 30, 12.5, 1/3)")
      ->capture_default_str();
  slice_cmd->add_flag("--json", slice.json, "Print the report as JSON");
  slice_cmd->add_option("--angle-tolerance", slice.angle_tolerance,
                        "Largest distance in radians between the requested and the exact rotation")
      ->capture_default_str()
      ->check(CLI::Range(1e-15, 0.1));
  slice_cmd->add_option("--disc-vertices", slice.disc_vertices, "Corners of the first disc polygons")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 16));
  slice_cmd->add_option("--max-disc-vertices", slice.max_disc_vertices,
                        "Refinement of the disc polygons stops at this many corners")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 16));
  slice_cmd->add_option("-o,--output", slice.output, "Write the report to this file instead of stdout");

  std::string check_path;
  CLI::App* check_cmd = app.add_subcommand("check", "Read and validate a scene file");
  check_cmd->add_option("scene", check_path, "Scene file (YAML or JSON)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  try {
    if (*slice_cmd) return run_slice(slice);
    if (*check_cmd) return run_check(check_path);
  } catch (const cagecheck::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error (please report it with the scene file): " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitUsage;
}
