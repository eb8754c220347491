#include "picture_commands.hpp"

#include "output_file.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/sim/simulate.hpp>
#include <cagecheck/io/trajectory_file.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace cagecheck::cli {

int run_render(const RenderArgs& args) {
  const ParsedNumber theta = parse_exact_number(args.theta);
  if (!theta.value) {
    std::cerr << "cagecheck render: --theta: " << theta.problem << "\n";
    return 64;
  }
  check_output_file(args.output);
  Scene scene;
  if (args.frame >= 0) {
    const Trajectory t = load_trajectory_file(args.scene);
    if (static_cast<std::size_t>(args.frame) >= t.frames.size()) {
      std::cerr << "cagecheck render: --frame " << args.frame << ": " << args.scene << " has " << t.frames.size() << " frames\n";
      return 64;
    }
    scene = t.frames[static_cast<std::size_t>(args.frame)].scene;
  } else {
    scene = load_scene_file(args.scene);
  }
  // The picture's rotation is exact (the slice drawn is the exact one at that rotation); the
  // requested angle is only an aim, as for `slice`.
  const double radians = std::remainder(to_double(*theta.value), 360.0) * M_PI / 180.0;
  const ExactRotation rotation =
      *theta.value == 0 ? identity_rotation() : rotation_near(radians, args.angle_tolerance);
  write_file_atomically(args.output, render_svg(scene, rotation, args.options));
  std::cerr << "wrote " << args.output << "\n";
  return 0;
}

int run_report(ReportArgs args) {
  check_output_file(args.output);
  const Scene scene = load_scene_file(args.scene);
  args.decentral.variant =
      args.variant == "min-width" ? DecentralVariant::MinWidth : DecentralVariant::Sampled;
  const VerifyReport verdict = verify(scene, args.verify);
  const DecentralReport decentral = decentralized_test(scene, args.decentral);
  if (args.options.scene_label.empty()) {
    args.options.scene_label = std::filesystem::path(args.scene).filename().string();
    if (!scene.name.empty()) args.options.scene_label = scene.name + " (" + args.options.scene_label + ")";
  }
  try {
    write_file_atomically(args.output, html_report(scene, verdict, decentral, args.options));
  } catch (const OutputError&) {
    std::cerr << "verdict " << verdict_name(verdict.verdict) << " (the page was not written)\n";
    throw;
  }
  std::cerr << "wrote " << args.output << " (verdict " << verdict_name(verdict.verdict) << ")\n";
  return verdict_exit_code(verdict.verdict);
}

}  // namespace cagecheck::cli
