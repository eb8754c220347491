// `cagecheck simulate`: the paper's controllers run from a scene, written as a trajectory
// (docs/simulation.md).
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/trajectory_file.hpp>
#include <cagecheck/sim/trajectory_check.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct SimulateArgs {
  std::string scene;
  std::string goal;  ///< "X,Y", empty: no transport
  int scatter = 0;
  double scatter_radius = 0.15;
  std::uint64_t seed = 1;
  SimOptions options;
  std::string output;
};

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// When the closure test first said closed, and when the controllers acted on it.
void print_closure(const Trajectory& t) {
  const std::optional<std::size_t> said = first_said_closed(t);
  const std::optional<std::size_t> acted = first_acted_closed(t);
  const char* test = closure_test_name(t.options.closure);
  if (!said) {
    std::cout << "the " << test << " closure test never said closed\n";
    return;
  }
  std::cout << "the " << test << " closure test first said closed at frame " << *said << " (step "
            << t.frames[*said].step << ")";
  if (acted && *acted != *said) {
    std::cout << "; the controllers acted on it from frame " << *acted << " (step "
              << t.frames[*acted].step << "), once the approach had settled";
  }
  std::cout << "\n";
}

int run_simulate(SimulateArgs args) {
  if (!args.goal.empty()) {
    double x = 0, y = 0;
    char tail = 0;
    if (std::sscanf(args.goal.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2 || !std::isfinite(x) ||
        !std::isfinite(y)) {
      std::cerr << "cagecheck simulate: --goal: expected X,Y (two numbers), found '" << args.goal
                << "'\n";
      return kExitUsage;
    }
    args.options.goal = Vec2{x, y};
  }
  if (args.scatter > 0)
    args.options.scatter = Scatter{args.scatter, args.scatter_radius, args.seed};
  check_output_files({args.output}, {args.scene});
  const Scene scene = load_scene_file(args.scene);
  // With a goal the run ends when the object arrives, possibly long before --steps.
  ProgressLine progress(static_cast<std::size_t>(args.options.steps), "steps",
                        args.options.goal.has_value());
  Trajectory t;
  try {
    t = simulate(scene, args.options, [&](int step) {
      if (step % 10 == 0) progress.update(static_cast<std::size_t>(step));
    });
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::cerr << "error: " << args.scene << ": cannot simulate: " << e.what() << "\n";
    return kExitInvalidInput;
  }
  progress.finish();
  write_file_atomically(args.output, trajectory_to_yaml(t));
  std::cout << "wrote " << t.frames.size() << " frames to " << args.output << " (P_d "
            << fixed(t.separation, 4) << ", L_sen " << fixed(t.sensor_range, 4) << ")\n";
  print_closure(t);
  std::cout << "last frame: step " << t.frames.back().step << ", phase "
            << phase_name(t.frames.back().phase) << "\n";
  return kExitOk;
}

void add_controller_options(CLI::App* cmd, ControllerParams& c) {
  cmd->add_option("--k", c.k, "Exponent k of eqs. 4 and 5")
      ->capture_default_str()
      ->check(in_range(1, 8));
  cmd->add_option("--standoff", c.standoff, "p_d: this far beyond a robot's radius from the object")
      ->capture_default_str()
      ->check(in_range(0.0, 1e6));
  cmd->add_option("--sensor-range", c.sensor_range, "L_sen of eq. 5 (0: P_d)")
      ->capture_default_str()
      ->check(in_range(0.0, 1e9));
  cmd->add_option("--gain", c.gain, "Multiplies eqs. 4 and 5 (their time scale)")
      ->capture_default_str()
      ->check(in_range(1e-9, 1e9));
  cmd->add_option("--beta-spin", c.beta_spin, "|beta_spin| of eq. 6")
      ->capture_default_str()
      ->check(in_range(0.0, 1e6));
  cmd->add_option("--max-speed", c.max_speed, "Speed limit of every robot")
      ->capture_default_str()
      ->check(in_range(1e-9, 1e6));
  cmd->add_option("--transport-speed", c.transport_speed, "The formation's speed to the goal")
      ->capture_default_str()
      ->check(in_range(0.0, 1e6));
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  SimOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Run the paper's controllers from a scene and write a trajectory (docs/simulation.md)");
  cmd->add_option("scene", args->scene, "Start scene (YAML or JSON)")->required();
  cmd->add_option("--goal", args->goal, "Transport the caged object's reference point to X,Y");
  cmd->add_option("--steps", o.steps, "Steps of the simulation at most")
      ->capture_default_str()
      ->check(in_range(0, 10000000));
  cmd->add_option("--dt", o.dt, "Time step")->capture_default_str()->check(in_range(1e-6, 10.0));
  add_closure_option(cmd, o.closure, "The test that sets k_spin: exact (verify) or decentral");
  add_variant_option(cmd, o.decentral.variant, "Decentralized variant for --closure decentral");
  cmd->add_option("--test-every", o.test_every, "Closure test and recorded frame every N steps")
      ->capture_default_str()
      ->check(in_range(1, 1000000));
  cmd->add_option("--scatter", args->scatter,
                  "Place this many robots at random left of the object instead")
      ->check(in_range(1, 10000));
  cmd->add_option("--radius", args->scatter_radius, "Radius of scattered robots")
      ->capture_default_str()
      ->check(in_range(1e-6, 1e6));
  cmd->add_option("--seed", args->seed, "Seed of --scatter")->capture_default_str();
  add_controller_options(cmd, o.controller);
  cmd->add_option("--time-limit", o.verify.time_limit,
                  "verify's time limit per closure test (exact)")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("-o,--output", args->output, "The trajectory file to write")->required();
  return {cmd, [args] { return run_simulate(*args); }};
}

}  // namespace cagecheck::cli
