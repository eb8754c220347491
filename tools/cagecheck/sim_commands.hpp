// `cagecheck simulate` and `cagecheck verify-trajectory` (docs/cli.md, docs/simulation.md).
#pragma once

#include <cagecheck/sim/simulate.hpp>

#include <string>

namespace cagecheck::cli {

struct SimulateArgs {
  std::string scene;
  std::string goal;  ///< "X,Y", empty: no transport
  std::string closure = "exact";
  std::string variant = "sampled";
  int scatter = 0;
  double scatter_radius = 0.15;
  std::uint64_t seed = 1;
  SimOptions options;
  std::string output;
};

struct VerifyTrajectoryArgs {
  std::string trajectory;
  int jobs = 0;
  VerifyOptions verify;
  bool json = false;
  std::string output;
};

/// Returns the exit code: 0, 2 for a scene the controllers cannot use, 64 for bad arguments.
int run_simulate(SimulateArgs args);
/// Returns 0 when closure is proven at some frame and at every later frame, 1 when a later frame
/// escapes (closure lost), 3 when it is never proven or a later frame is undecided (docs/cli.md).
int run_verify_trajectory(VerifyTrajectoryArgs args);

}  // namespace cagecheck::cli
