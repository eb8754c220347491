// A simulation of the paper's controllers (Wang & Kumar, sections 2.2 and 6): robots approach the
// object (eq. 4), keep their separations (eq. 5), spin around it while their closure test says it
// can escape (eq. 6, k_spin), and, once it is closed, carry it to a goal in formation. The
// dynamics run in doubles; every recorded frame is an exact scene (positions on a 1e-6 grid, as
// simulated), so `verify_trajectory` checks the paper's claims frame by frame with the exact
// verifier (docs/simulation.md).
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/sim/potential_fields.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cagecheck {

/// The controller's stage (the paper's Fig. 3): approach (eq. 4 and 5 only), search (spinning
/// while the closure test says the object can escape), closed (the test says it cannot), transport
/// (the formation moves to the goal), arrived (the object's reference point is at the goal).
enum class SimPhase { Approach, Search, Closed, Transport, Arrived };
const char* phase_name(SimPhase phase);
std::optional<SimPhase> phase_from_name(std::string_view name);

/// Which test sets k_spin: the exact verifier on the whole scene (a centralized ground truth), or
/// the paper's decentralized test, each robot from its own two neighbour pairs.
enum class ClosureTest { Exact, Decentral };
const char* closure_test_name(ClosureTest test);

/// Parameters of eqs. (4)-(6) and the robots' limits.
struct ControllerParams {
  int k = 1;                ///< exponent of eqs. (4) and (5), k >= 1
  double standoff = 0.05;   ///< p_d lies this far beyond a robot's radius from the object
  double sensor_range = 0;  ///< L_sen of eq. (5); 0: P_d (the least that sees neighbours at P_d)
  double beta_spin = 0.3;   ///< |beta_spin| of eq. (6)
  double max_speed = 1.0;   ///< |u| is clipped to this
  double transport_speed = 0.2;  ///< the formation's common velocity towards the goal
  /// Multiplies eqs. (4) and (5) (the paper's u = beta_i has none; 1 is the paper's). Both are
  /// homogeneous of degree 2k in length, so on small scenes they are weak: the gain sets their
  /// time scale without changing where they balance.
  double gain = 1.0;
};

/// Robots placed at random left of the object, as in the paper's Fig. 10 (instead of the scene's).
struct Scatter {
  int count = 0;
  double radius = 0.15;
  std::uint64_t seed = 1;
};

struct SimOptions {
  ControllerParams controller;
  std::optional<Vec2> goal;  ///< transport target of the object's reference point
  std::optional<Scatter> scatter;
  int steps = 3000;
  double dt = 0.01;
  ClosureTest closure = ClosureTest::Exact;
  int test_every = 10;         ///< the closure test runs, and a frame is recorded, every N steps
  double settle_speed = 0.02;  ///< approach ends (search starts) when every robot is this slow
  double goal_tolerance = 0.05;
  /// For the exact closure test: 30 s, half of one verify's default, since the test runs every
  /// test_every steps and a simulation holds many of them.
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 30;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
  DecentralOptions decentral;  ///< for the decentralized closure test
};

/// One recorded frame: the exact scene as simulated, the phase, which robots spin, and what the
/// controller's closure test said (exact: caged / escapes / undecided / immobilized / invalid;
/// decentral: closed / open).
struct SimFrame {
  int step = 0;
  double time = 0;
  SimPhase phase = SimPhase::Approach;
  Scene scene;
  std::vector<bool> spinning;
  std::string test_says;
  /// Per robot: a rational upper bound on the farthest its centre got from its place at the
  /// previous frame, over every simulated step since (robots move in straight segments between
  /// steps, so the farthest point of each segment is an end). Empty for the first frame, and in
  /// trajectory files written before it was recorded. `verify-trajectory --continuous` uses it.
  std::vector<Rational> drift;
};

struct Trajectory {
  std::string source;  ///< the start scene's file
  SimOptions options;
  double separation = 0;    ///< P_d = S(p_d) / n used by eq. (5)
  double sensor_range = 0;  ///< L_sen used
  std::vector<SimFrame> frames;
};

/// Runs the controllers from `start` for `options.steps` steps (or until the object arrives at
/// the goal). `progress(step)` is called after each step. Throws std::invalid_argument for
/// options out of range or a start scene the controllers cannot use (no robots, an object not
/// star-shaped about its reference point).
Trajectory simulate(const Scene& start, const SimOptions& options,
                    const std::function<void(int)>& progress = {});

}  // namespace cagecheck
