// `cagecheck render`: the world beside the slice at one orientation, as one SVG
// (docs/rendering.md); a scene file, or a frame of a trajectory.
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/trajectory_file.hpp>
#include <cagecheck/render/render_svg.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct RenderArgs {
  std::string scene;
  int frame = -1;  ///< >= 0: `scene` is a trajectory file, draw this frame
  std::string theta = "0";
  double angle_tolerance = 1e-9;
  PictureOptions options;
  std::string output;
};

// What a scene with curved outlines is drawn as: its inner polygons at the default tolerance,
// the scene a cage of the curves is proven on (docs/theory.md, "Curved outlines"), said under
// the title.
Scene drawn_scene(const CurvedScene& curved, PictureOptions& options) {
  if (!curved.has_curves()) return curved.scene;
  const Rational tolerance = default_flatten_tolerance(curved);
  const auto flat = flatten(curved, tolerance);
  // The reader flattened the scene at this tolerance already, so this does not fail.
  const Scene& inner = std::get<FlattenedScene>(flat).inner;
  options.caption.push_back("curves drawn as their inner polygons, within " +
                            to_exact_text(tolerance) + ": what a cage is proven on");
  return inner;
}

int run_render(const RenderArgs& args) {
  const ParsedNumber theta = parse_exact_number(args.theta);
  if (!theta.value) {
    std::cerr << "cagecheck render: --theta: " << theta.problem << "\n";
    return kExitUsage;
  }
  check_output_files({args.output}, {args.scene});
  warn_unless_extension(args.output, ".svg", "SVG");
  Scene scene;
  PictureOptions options = args.options;
  if (args.frame >= 0) {
    const Trajectory t = load_trajectory_file(args.scene);
    if (static_cast<std::size_t>(args.frame) >= t.frames.size()) {
      std::cerr << "cagecheck render: --frame " << args.frame << ": " << args.scene << " has "
                << t.frames.size() << " frames\n";
      return kExitUsage;
    }
    scene = t.frames[static_cast<std::size_t>(args.frame)].scene;
  } else {
    scene = drawn_scene(load_curved_scene_file(args.scene), options);
  }
  // The picture's rotation is exact (the slice drawn is the exact one at that rotation); the
  // requested angle is only an aim, as for `slice`.
  const double radians = std::remainder(to_double(*theta.value), 360.0) * M_PI / 180.0;
  const ExactRotation rotation =
      *theta.value == 0 ? identity_rotation() : rotation_near(radians, args.angle_tolerance);
  write_file_atomically(args.output, render_svg(scene, rotation, options));
  std::cerr << "wrote " << args.output << "\n";
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw the world beside the slice at one orientation as SVG (docs/rendering.md)");
  cmd->add_option("scene", args->scene, "Scene file (YAML or JSON), or a trajectory with --frame")
      ->required();
  cmd->add_option("--frame", args->frame, "Draw this frame of a trajectory file (from simulate)")
      ->check(in_range(0, 100000000));
  cmd->add_option("--theta", args->theta,
                  "Orientation in degrees relative to the file's pose (exact text)")
      ->capture_default_str();
  cmd->add_option("--angle-tolerance", args->angle_tolerance,
                  "Largest distance in radians between the requested and the exact rotation")
      ->capture_default_str()
      ->check(in_range(1e-15, 0.1));
  cmd->add_option("--disc-vertices", args->options.disc_vertices,
                  "Corners of the robots' inscribed polygons")
      ->capture_default_str()
      ->check(in_range(4, 4096));
  cmd->add_option("--size", args->options.panel_pixels, "Width of each panel in pixels")
      ->capture_default_str()
      ->check(in_range(100.0, 4000.0));
  cmd->add_option("-o,--output", args->output, "The SVG file to write")->required();
  return {cmd, [args] { return run_render(*args); }};
}

}  // namespace cagecheck::cli
