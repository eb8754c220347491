// The cagecheck command line: parses arguments, calls the library, prints, and maps results to
// exit codes (docs/cli.md). It holds no geometry.
#include <cagecheck/cagecheck.hpp>

#include "batch.hpp"
#include "output_file.hpp"
#include "picture_commands.hpp"
#include "sim_commands.hpp"
#include "threshold_option.hpp"
#include "usage_hint.hpp"
#include "exit_codes.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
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

void check_outputs(std::initializer_list<std::string> paths) {
  for (const std::string& p : paths) {
    if (!p.empty()) cagecheck::cli::check_output_file(p);
  }
}

int run_slice(const SliceArgs& args) {
  const cagecheck::ParsedNumber theta = cagecheck::parse_exact_number(args.theta);
  if (!theta.value) {
    std::cerr << "cagecheck slice: --theta: " << theta.problem << "\n";
    return kExitUsage;
  }
  check_outputs({args.output});
  const cagecheck::Scene scene = cagecheck::load_scene_file(args.scene);
  cagecheck::SliceOptions options;
  options.disc_vertices = args.disc_vertices;
  options.max_disc_vertices = args.max_disc_vertices;
  // Degrees to radians: the target is only an aim; the rotation actually used is exact and its
  // angle is bounded rigorously in the report.
  const double radians = std::remainder(cagecheck::to_double(*theta.value), 360.0) * M_PI / 180.0;
  const cagecheck::SliceReport report = cagecheck::compute_slice_near(
      scene, *theta.value == 0 ? 0.0 : radians, args.angle_tolerance, options);
  cagecheck::cli::write_or_print(
      args.json ? cagecheck::slice_report_json(report)
                : "scene            " + scene.source + "\n" + cagecheck::slice_report_text(report),
      args.output);
  return kExitOk;
}

struct VerifyArgs {
  std::string scene;
  bool json = false;
  std::string threshold;
  std::string mode = "certified";
  cagecheck::VerifyOptions options;
  std::string witness;
  std::string output;
};

int run_verify(VerifyArgs args) {
  if (!args.threshold.empty()) {
    std::string problem;
    const auto t = cagecheck::cli::parse_threshold_option(args.threshold, problem);
    if (!t) {
      std::cerr << "cagecheck verify: " << problem << "\n";
      return kExitUsage;
    }
    args.options.threshold_infinite = t->infinite;
    if (t->value) args.options.threshold = *t->value;
  }
  args.options.mode = args.mode == "sampled" ? cagecheck::VerifyMode::Sampled : cagecheck::VerifyMode::Certified;
  check_outputs({args.witness, args.output});
  const cagecheck::Scene scene = cagecheck::load_scene_file(args.scene);
  const cagecheck::VerifyReport report = cagecheck::verify(scene, args.options);
  // A witness that cannot be written is an error, but the verdict is still reported.
  std::optional<cagecheck::cli::OutputError> witness_failure;
  if (!args.witness.empty()) {
    if (report.witness) {
      try {
        cagecheck::cli::write_file_atomically(args.witness, cagecheck::witness_json(*report.witness));
      } catch (const cagecheck::cli::OutputError& e) {
        witness_failure = e;
      }
    } else {
      std::cerr << "cagecheck verify: no witness to write (verdict " << cagecheck::verdict_name(report.verdict) << ")\n";
    }
  }
  cagecheck::cli::write_or_print(
      args.json ? cagecheck::verify_report_json(report)
                : "scene            " + scene.source + "\n" + cagecheck::verify_report_text(report),
      args.output);
  if (witness_failure) throw *witness_failure;
  return cagecheck::verdict_exit_code(report.verdict);
}

int run_validate(const std::string& scene_path, const std::string& witness_path, const std::string& threshold) {
  std::optional<cagecheck::cli::ThresholdOption> given;
  if (!threshold.empty()) {
    std::string problem;
    given = cagecheck::cli::parse_threshold_option(threshold, problem);
    if (!given) {
      std::cerr << "cagecheck validate: " << problem << "\n";
      return kExitUsage;
    }
  }
  const cagecheck::Scene scene = cagecheck::load_scene_file(scene_path);
  const cagecheck::EscapeWitness witness = cagecheck::load_witness_file(witness_path);
  std::optional<cagecheck::Rational> d = scene.threshold;
  if (given && given->infinite) d.reset();
  if (given && given->value) d = *given->value;
  const cagecheck::WitnessCheck check = cagecheck::validate_witness(scene, witness, d);
  if (check.valid) {
    std::cout << "valid: the witness is a collision-free escape (" << witness.poses.size() << " poses)\n";
    return kExitOk;
  }
  std::cout << "rejected: " << check.problem << "\n";
  return 1;
}

struct CrosscheckArgs {
  std::vector<std::string> scenes;
  std::string generate;
  std::uint64_t seed = 1;
  std::uint64_t count = 100;
  std::uint64_t first = 0;
  int jobs = 0;
  std::string save_dir;
  std::string render_dir;
  bool json = false;
  std::string variant = "sampled";
  bool shrink = true;
  cagecheck::CrosscheckOptions options;
};

cagecheck::Verdict verdict_from_name(const std::string& name) {
  for (cagecheck::Verdict v : {cagecheck::Verdict::Caged, cagecheck::Verdict::Escapes, cagecheck::Verdict::Invalid,
                               cagecheck::Verdict::Undecided, cagecheck::Verdict::Immobilized,
                               cagecheck::Verdict::ClosedAtSamples, cagecheck::Verdict::OpenAtSamples}) {
    if (name == cagecheck::verdict_name(v)) return v;
  }
  return cagecheck::Verdict::Undecided;
}

int run_crosscheck(CrosscheckArgs args) {
  if (args.scenes.empty() == args.generate.empty()) {
    std::cerr << "cagecheck crosscheck: give scene files or --generate FAMILY, not both\n";
    return kExitUsage;
  }
  args.options.decentral.variant =
      args.variant == "min-width" ? cagecheck::DecentralVariant::MinWidth : cagecheck::DecentralVariant::Sampled;
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  if (!args.save_dir.empty()) cagecheck::cli::make_output_directory(args.save_dir);
  if (!args.render_dir.empty()) cagecheck::cli::make_output_directory(args.render_dir);
  const std::size_t count = args.generate.empty() ? args.scenes.size() : static_cast<std::size_t>(args.count);
  const auto& families = cagecheck::generator_families();
  auto work = [&](std::size_t k) -> std::string {
    // Generated scene numbers start at --first, so that a long run can be split into chunks
    // (across machines or sittings) whose union is exactly the run of the whole range.
    const std::size_t i = args.generate.empty() ? k : static_cast<std::size_t>(args.first) + k;
    nlohmann::json line{{"index", i}};
    try {
      const std::string family = args.generate == "all" ? families[i % families.size()] : args.generate;
      const cagecheck::Scene scene = args.generate.empty() ? cagecheck::load_scene_file(args.scenes[i])
                                                           : cagecheck::generate_scene(family, args.seed, i);
      const cagecheck::CrosscheckRecord r = cagecheck::crosscheck_scene(scene, args.options);
      line["name"] = args.generate.empty() ? args.scenes[i] : r.name;
      line["decentral"] = r.decentral_closed ? "closed" : "open";
      line["preconditions_met"] = r.decentral_preconditions_met;
      line["exact"] = cagecheck::verdict_name(r.exact.verdict);
      line["seconds"] = r.exact.seconds;
      line["decentral_seconds"] = r.decentral_seconds;
      line["arcs"] = r.exact.arcs;
      if (r.exact.verdict == cagecheck::Verdict::Undecided) line["reason"] = r.exact.reason;
      const char* kind = r.false_closure() ? "false-closure" : r.missed_closure() ? "missed-closure" : nullptr;
      line["disagreement"] = kind ? nlohmann::json(kind) : nlohmann::json(nullptr);
      if (kind && (!args.save_dir.empty() || !args.render_dir.empty())) {
        // Saved (and drawn) shrunk to the fewest robots and object vertices that still disagree.
        const cagecheck::ShrunkDisagreement shrunk =
            args.shrink ? cagecheck::shrink_disagreement(scene, r, args.options) : cagecheck::ShrunkDisagreement{scene, r};
        cagecheck::Scene saved = shrunk.scene;
        const cagecheck::CrosscheckRecord& small = shrunk.record;
        saved.expected_verdict = cagecheck::verdict_name(small.exact.verdict);
        char base[64];
        std::snprintf(base, sizeof base, "%s-%05zu", kind, i);
        const std::string verdicts = std::string("decentralized test ") + (r.decentral_closed ? "closed" : "open") +
                                     ", exact verdict " + cagecheck::verdict_name(r.exact.verdict);
        line["saved_robots"] = saved.robots.size();
        line["saved_vertices"] = saved.object.outer.size();
        if (!args.save_dir.empty()) {
          const std::filesystem::path dir(args.save_dir);
          const std::string text = std::string("# ") + kind + ": " + verdicts + " (cagecheck crosscheck)\n" +
                                   cagecheck::scene_to_yaml(saved);
          cagecheck::cli::write_file_atomically((dir / (std::string(base) + ".yaml")).string(), text);
          if (small.exact.witness) {
            cagecheck::cli::write_file_atomically((dir / (std::string(base) + ".witness.json")).string(),
                                                  cagecheck::witness_json(*small.exact.witness));
          }
          line["saved"] = (dir / (std::string(base) + ".yaml")).string();
        }
        if (!args.render_dir.empty()) {
          cagecheck::PictureOptions picture;
          picture.caption = {std::string(kind) + ": " + verdicts,
                             "shrunk to " + std::to_string(saved.robots.size()) + " robots and " +
                                 std::to_string(saved.object.outer.size()) + " object vertices; shown at the start pose"};
          if (small.exact.witness) picture.witness = *small.exact.witness;
          const std::string file = (std::filesystem::path(args.render_dir) / (std::string(base) + ".svg")).string();
          cagecheck::cli::write_file_atomically(file, cagecheck::render_svg(saved, cagecheck::identity_rotation(), picture));
          line["rendered"] = file;
        }
      }
    } catch (const std::exception& e) {
      line["error"] = e.what();
    }
    return line.dump();
  };
  // Scenes outside the decentralized test's preconditions are counted apart: the test's answer
  // means nothing there, and mixing them in would blame or credit it for scenes it does not claim.
  cagecheck::ConfusionMatrix matrix, outside;
  std::vector<std::string> disagreements;
  std::size_t errors = 0;
  const std::size_t done = cagecheck::cli::run_batch(count, args.jobs, work, [&](std::size_t, const std::string& text) {
    if (args.json) std::cout << text << "\n" << std::flush;
    const nlohmann::json line = nlohmann::json::parse(text);
    if (line.contains("error")) {
      ++errors;
      if (!args.json) std::cerr << "error: " << line["error"].get<std::string>() << "\n";
      return;
    }
    cagecheck::CrosscheckRecord r;
    r.decentral_closed = line["decentral"] == "closed";
    r.exact.verdict = verdict_from_name(line["exact"].get<std::string>());
    const bool met = line.value("preconditions_met", true);
    (met ? matrix : outside).add(r);
    if (!line["disagreement"].is_null()) {
      disagreements.push_back(line["disagreement"].get<std::string>() + ": " + line["name"].get<std::string>() +
                              (met ? "" : " (outside the test's preconditions)"));
    }
  });
  if (args.json) {
    nlohmann::json summary{{"summary", {{"scenes", count}, {"first", args.generate.empty() ? 0 : args.first},
                                        {"finished", done}, {"errors", errors},
                                        {"decentral_closed", {{"caged", matrix.count[0][0]}, {"escapes", matrix.count[0][1]}, {"undecided", matrix.count[0][2]}}},
                                        {"decentral_open", {{"caged", matrix.count[1][0]}, {"escapes", matrix.count[1][1]}, {"undecided", matrix.count[1][2]}}},
                                        {"outside_preconditions",
                                         {{"scenes", outside.total()},
                                          {"decentral_closed", {{"caged", outside.count[0][0]}, {"escapes", outside.count[0][1]}, {"undecided", outside.count[0][2]}}},
                                          {"decentral_open", {{"caged", outside.count[1][0]}, {"escapes", outside.count[1][1]}, {"undecided", outside.count[1][2]}}}}}}}};
    std::cout << summary.dump() << "\n";
  } else {
    std::cout << "scenes meeting the decentralized test's preconditions: " << matrix.total() << "\n" << matrix.text();
    if (outside.total() > 0) {
      std::cout << "scenes outside its preconditions (fewer than three robots, robots not all around the object, a "
                   "robot in a hole, or obstacles): "
                << outside.total() << "\n"
                << outside.text();
    }
    if (errors) std::cout << errors << " scene(s) could not be read\n";
    for (const std::string& d : disagreements) std::cout << "  " << d << "\n";
  }
  if (done < count) std::cerr << "interrupted: " << done << " of " << count << " scenes finished\n";
  return kExitOk;
}

int run_check(const std::string& path) {
  const cagecheck::Scene scene = cagecheck::load_scene_file(path);
  // Everything verify would refuse the scene for, not only what the reader checks.
  const std::vector<std::string> problems = cagecheck::invalid_scene_problems(scene);
  if (!problems.empty()) {
    for (const std::string& p : problems) std::cerr << "error: " << path << ": " << p << "\n";
    return kExitInvalidInput;
  }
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
  app.set_version_flag("--version", std::string("cagecheck ") + CAGECHECK_VERSION);

  SliceArgs slice;
  CLI::App* slice_cmd = app.add_subcommand(
      "slice", "Exact free space of the reference point at one orientation (docs/theory.md)");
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

  VerifyArgs verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "Is the object caged? Certified over every orientation (docs/theory.md)");
  verify_cmd->add_option("scene", verify.scene, "Scene file (YAML or JSON)")->required();
  verify_cmd->add_flag("--json", verify.json, "Print the report as JSON");
  verify_cmd->add_option("--threshold", verify.threshold, "Escape distance d (overrides the scene's; inf for infinity)");
  verify_cmd->add_option("--mode", verify.mode, "certified (proofs) or sampled (the paper's Prop. 2 at samples)")
      ->capture_default_str()
      ->check(CLI::IsMember({"certified", "sampled"}));
  verify_cmd->add_option("--slices", verify.options.slices, "Sampled mode: number of sample orientations")
      ->capture_default_str()
      ->check(CLI::Range(2, 100000));
  verify_cmd->add_option("--initial-arcs", verify.options.initial_arcs, "Certified mode: arcs of the first partition")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 20));
  verify_cmd->add_option("--max-arcs", verify.options.max_arcs, "Certified mode: refinement stops at this many arcs")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 22));
  verify_cmd->add_option("--time-limit", verify.options.time_limit, "Seconds before answering undecided")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  verify_cmd->add_option("--disc-vertices", verify.options.disc_vertices, "Corners of the first disc polygons")
      ->capture_default_str()
      ->check(CLI::Range(8, 1 << 16));
  verify_cmd->add_option("--max-disc-vertices", verify.options.max_disc_vertices, "Disc polygons are refined up to this")
      ->capture_default_str()
      ->check(CLI::Range(8, 1 << 16));
  verify_cmd->add_option("--witness", verify.witness, "Write the escape witness (exact) to this file");
  verify_cmd->add_option("-o,--output", verify.output, "Write the report to this file instead of stdout");

  std::string validate_scene, validate_witness, validate_threshold;
  CLI::App* validate_cmd = app.add_subcommand("validate", "Check an escape witness file with the independent validator");
  validate_cmd->add_option("scene", validate_scene, "Scene file")->required();
  validate_cmd->add_option("witness", validate_witness, "Witness file written by verify --witness")->required();
  validate_cmd->add_option("--threshold", validate_threshold, "Escape distance d (overrides the scene's; inf for infinity)");

  std::string decentral_scene, decentral_variant = "sampled", decentral_output;
  bool decentral_json = false;
  cagecheck::DecentralOptions decentral_options;
  CLI::App* decentral_cmd = app.add_subcommand(
      "decentral", "The paper's decentralized neighbour-pair test (not a proof; docs/theory.md)");
  decentral_cmd->add_option("scene", decentral_scene, "Scene file (YAML or JSON)")->required();
  decentral_cmd->add_option("--variant", decentral_variant, "sampled (every --dtheta) or min-width (gap rule)")
      ->capture_default_str()
      ->check(CLI::IsMember({"sampled", "min-width"}));
  decentral_cmd->add_option("--dtheta", decentral_options.dtheta_degrees, "Sample spacing in degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 90.0));
  decentral_cmd->add_flag("--json", decentral_json, "Print the report as JSON");
  decentral_cmd->add_option("-o,--output", decentral_output, "Write the report to this file instead of stdout");

  std::string generate_family, generate_out;
  std::uint64_t generate_seed = 1, generate_count = 10, generate_first = 0;
  CLI::App* generate_cmd = app.add_subcommand("generate", "Write seeded, reproducible scenes of a family (docs/generator.md)");
  std::vector<std::string> family_names = cagecheck::generator_families();
  family_names.push_back("all");
  generate_cmd->add_option("--family", generate_family, "ring, star, nonconvex, holed, mixed, obstacles, thin, or all")
      ->required()
      ->check(CLI::IsMember(family_names));
  generate_cmd->add_option("--seed", generate_seed, "Random seed")->capture_default_str();
  generate_cmd->add_option("--count", generate_count, "Number of scenes")->capture_default_str()->check(CLI::Range(1, 10000000));
  generate_cmd->add_option("--first", generate_first, "Index of the first scene (as a property or crosscheck names it)")
      ->capture_default_str();
  generate_cmd->add_option("--out", generate_out, "Directory for the scene files (created if missing)")->required();

  CrosscheckArgs cross;
  CLI::App* cross_cmd = app.add_subcommand("crosscheck", "The decentralized test against verify, over many scenes");
  cross_cmd->add_option("scenes", cross.scenes, "Scene files");
  cross_cmd->add_option("--generate", cross.generate, "Generate scenes of this family instead (or all)")
      ->check(CLI::IsMember(family_names));
  cross_cmd->add_option("--seed", cross.seed, "Seed for --generate")->capture_default_str();
  cross_cmd->add_option("--count", cross.count, "Number of scenes for --generate")->capture_default_str();
  cross_cmd->add_option("--first", cross.first, "Number of the first generated scene (to split a run)")
      ->capture_default_str();
  cross_cmd->add_option("--jobs", cross.jobs, "Worker processes (default: all cores)");
  cross_cmd->add_option("--save-disagreements", cross.save_dir, "Write every disagreement here as a scene file");
  cross_cmd->add_option("--render", cross.render_dir, "Draw every disagreement here as an SVG picture");
  cross_cmd->add_flag("--json", cross.json, "JSON lines: one per scene, then a summary");
  cross_cmd->add_flag("!--no-shrink", cross.shrink, "Save disagreements as found, not shrunk");
  cross_cmd->add_option("--variant", cross.variant, "Decentralized variant: sampled or min-width")
      ->capture_default_str()
      ->check(CLI::IsMember({"sampled", "min-width"}));
  cross_cmd->add_option("--dtheta", cross.options.decentral.dtheta_degrees, "Decentralized sample spacing (degrees)")
      ->capture_default_str();
  cross.options.verify.time_limit = 20;
  cross_cmd->add_option("--time-limit", cross.options.verify.time_limit, "verify's time limit per scene (seconds)")
      ->capture_default_str();
  cross_cmd->add_option("--max-arcs", cross.options.verify.max_arcs,
                        "verify's arc limit per scene (a limit that does not depend on the machine's speed)")
      ->capture_default_str()
      ->check(CLI::Range(4, 4194304));

  cagecheck::cli::RenderArgs render;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Draw the world beside the slice at one orientation as SVG (docs/rendering.md)");
  render_cmd->add_option("scene", render.scene, "Scene file (YAML or JSON), or a trajectory with --frame")->required();
  render_cmd->add_option("--frame", render.frame, "Draw this frame of a trajectory file (from simulate)")
      ->check(CLI::Range(0, 100000000));
  render_cmd->add_option("--theta", render.theta, "Orientation in degrees relative to the file's pose (exact text)")
      ->capture_default_str();
  render_cmd->add_option("--angle-tolerance", render.angle_tolerance,
                         "Largest distance in radians between the requested and the exact rotation")
      ->capture_default_str()
      ->check(CLI::Range(1e-15, 0.1));
  render_cmd->add_option("--disc-vertices", render.options.disc_vertices, "Corners of the robots' inscribed polygons")
      ->capture_default_str()
      ->check(CLI::Range(4, 4096));
  render_cmd->add_option("--size", render.options.panel_pixels, "Width of each panel in pixels")
      ->capture_default_str()
      ->check(CLI::Range(100.0, 4000.0));
  render_cmd->add_option("-o,--output", render.output, "The SVG file to write")->required();

  cagecheck::cli::ReportArgs report;
  CLI::App* report_cmd = app.add_subcommand(
      "report", "Verify, run the decentralized test, and write one self-contained HTML page (docs/rendering.md)");
  report_cmd->add_option("scene", report.scene, "Scene file (YAML or JSON)")->required();
  report_cmd->add_option("--max-slices", report.options.max_slices, "Slider positions at most (arcs are subsampled)")
      ->capture_default_str()
      ->check(CLI::Range(2, 2000));
  report_cmd->add_option("--disc-vertices", report.options.disc_vertices, "Corners of the robots' inscribed polygons")
      ->capture_default_str()
      ->check(CLI::Range(4, 4096));
  report_cmd->add_option("--max-arcs", report.verify.max_arcs, "verify: refinement stops at this many arcs")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 22));
  report_cmd->add_option("--time-limit", report.verify.time_limit, "verify: seconds before answering undecided")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  report_cmd->add_option("--variant", report.variant, "Decentralized variant: sampled or min-width")
      ->capture_default_str()
      ->check(CLI::IsMember({"sampled", "min-width"}));
  report_cmd->add_option("--dtheta", report.decentral.dtheta_degrees, "Decentralized sample spacing (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 90.0));
  report_cmd->add_option("-o,--output", report.output, "The HTML file to write")->required();

  cagecheck::cli::SimulateArgs sim;
  CLI::App* sim_cmd = app.add_subcommand(
      "simulate", "Run the paper's controllers from a scene and write a trajectory (docs/simulation.md)");
  sim_cmd->add_option("scene", sim.scene, "Start scene (YAML or JSON)")->required();
  sim_cmd->add_option("--goal", sim.goal, "Transport the caged object's reference point to X,Y");
  sim_cmd->add_option("--steps", sim.options.steps, "Steps of the simulation at most")
      ->capture_default_str()
      ->check(CLI::Range(0, 10000000));
  sim_cmd->add_option("--dt", sim.options.dt, "Time step")->capture_default_str()->check(CLI::Range(1e-6, 10.0));
  sim_cmd->add_option("--closure", sim.closure, "The test that sets k_spin: exact (verify) or decentral")
      ->capture_default_str()
      ->check(CLI::IsMember({"exact", "decentral"}));
  sim_cmd->add_option("--variant", sim.variant, "Decentralized variant for --closure decentral")
      ->capture_default_str()
      ->check(CLI::IsMember({"sampled", "min-width"}));
  sim_cmd->add_option("--test-every", sim.options.test_every, "Closure test and recorded frame every N steps")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sim_cmd->add_option("--scatter", sim.scatter, "Place this many robots at random left of the object instead")
      ->check(CLI::Range(1, 10000));
  sim_cmd->add_option("--radius", sim.scatter_radius, "Radius of scattered robots")->capture_default_str()->check(CLI::Range(1e-6, 1e6));
  sim_cmd->add_option("--seed", sim.seed, "Seed of --scatter")->capture_default_str();
  sim_cmd->add_option("--k", sim.options.controller.k, "Exponent k of eqs. 4 and 5")->capture_default_str()->check(CLI::Range(1, 8));
  sim_cmd->add_option("--standoff", sim.options.controller.standoff, "p_d: this far beyond a robot's radius from the object")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sim_cmd->add_option("--sensor-range", sim.options.controller.sensor_range, "L_sen of eq. 5 (0: P_d)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  sim_cmd->add_option("--gain", sim.options.controller.gain, "Multiplies eqs. 4 and 5 (their time scale)")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1e9));
  sim_cmd->add_option("--beta-spin", sim.options.controller.beta_spin, "|beta_spin| of eq. 6")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sim_cmd->add_option("--max-speed", sim.options.controller.max_speed, "Speed limit of every robot")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1e6));
  sim_cmd->add_option("--transport-speed", sim.options.controller.transport_speed, "The formation's speed to the goal")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sim.options.verify.time_limit = 30;
  sim_cmd->add_option("--time-limit", sim.options.verify.time_limit, "verify's time limit per closure test (exact)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  sim_cmd->add_option("-o,--output", sim.output, "The trajectory file to write")->required();

  cagecheck::cli::VerifyTrajectoryArgs vtraj;
  CLI::App* vtraj_cmd = app.add_subcommand(
      "verify-trajectory", "Verify closure at every frame of a trajectory; report where it is lost (docs/simulation.md)");
  vtraj_cmd->add_option("trajectory", vtraj.trajectory, "Trajectory file written by simulate")->required();
  vtraj_cmd->add_option("--jobs", vtraj.jobs, "Worker processes (default: all cores)");
  vtraj.verify.time_limit = 60;
  vtraj_cmd->add_option("--time-limit", vtraj.verify.time_limit, "verify's time limit per frame (seconds)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  vtraj_cmd->add_option("--max-arcs", vtraj.verify.max_arcs, "verify's arc limit per frame")
      ->capture_default_str()
      ->check(CLI::Range(4, 1 << 22));
  vtraj_cmd->add_flag("--json", vtraj.json, "Print the result as JSON");
  vtraj_cmd->add_option("-o,--output", vtraj.output, "Write the result to this file instead of stdout");

  std::string check_path;
  CLI::App* check_cmd = app.add_subcommand("check", "Read and validate a scene file");
  check_cmd->add_option("scene", check_path, "Scene file (YAML or JSON)")->required();

  // Every command's --help ends with its exit codes.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    sub->footer(cagecheck::cli::exit_codes_help(sub->get_name()));
  }
  app.footer("Exit codes depend on the command: cagecheck COMMAND --help lists them (docs/cli.md).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {
      if (const auto hint = cagecheck::cli::usage_hint(app, argc, argv)) {
        std::cerr << *hint << "\n";
        return kExitUsage;
      }
    }
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }

  try {
    if (*slice_cmd) return run_slice(slice);
    if (*check_cmd) return run_check(check_path);
    if (*render_cmd) return cagecheck::cli::run_render(render);
    if (*report_cmd) return cagecheck::cli::run_report(report);
    if (*cross_cmd) return run_crosscheck(cross);
    if (*sim_cmd) return cagecheck::cli::run_simulate(sim);
    if (*vtraj_cmd) return cagecheck::cli::run_verify_trajectory(vtraj);
    if (*generate_cmd) {
      cagecheck::cli::make_output_directory(generate_out);
      const auto& families = cagecheck::generator_families();
      for (std::uint64_t i = generate_first; i < generate_first + generate_count; ++i) {
        const std::string family = generate_family == "all" ? families[i % families.size()] : generate_family;
        char name[64];
        std::snprintf(name, sizeof name, "%s-%llu-%05llu.yaml", family.c_str(),
                      static_cast<unsigned long long>(generate_seed), static_cast<unsigned long long>(i));
        cagecheck::cli::write_file_atomically((std::filesystem::path(generate_out) / name).string(),
                                              cagecheck::scene_to_yaml(cagecheck::generate_scene(family, generate_seed, i)));
      }
      std::cout << "wrote " << generate_count << " scene(s) to " << generate_out << "\n";
      return kExitOk;
    }
    if (*decentral_cmd) {
      check_outputs({decentral_output});
      decentral_options.variant = decentral_variant == "min-width" ? cagecheck::DecentralVariant::MinWidth
                                                                   : cagecheck::DecentralVariant::Sampled;
      const cagecheck::Scene scene = cagecheck::load_scene_file(decentral_scene);
      const cagecheck::DecentralReport report = cagecheck::decentralized_test(scene, decentral_options);
      cagecheck::cli::write_or_print(
          decentral_json ? cagecheck::decentral_report_json(report)
                         : "scene               " + scene.source + "\n" + cagecheck::decentral_report_text(report),
          decentral_output);
      return report.closed ? kExitOk : 1;
    }
    if (*verify_cmd) return run_verify(verify);
    if (*validate_cmd) return run_validate(validate_scene, validate_witness, validate_threshold);
  } catch (const cagecheck::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const cagecheck::cli::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error (please report it with the scene file): " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitUsage;
}
