// How far the robots may drift before the object gets out: a certified bracket on the
// robustness margin of a cage (docs/theory.md, "How good is a cage: the robustness margin").
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

struct MarginOptions {
  /// Each verify's limits; its time limit is per verify (20 s by default, as crosscheck's).
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 20;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
  /// Each bisection stops when its bracket is this narrow relative to its upper end (0.05: within
  /// 5%), or after `steps` steps: near the critical margin each verify takes longest.
  double tolerance = 0.05;
  int steps = 20;              ///< at most this many bisection steps for each bound
  double time_budget = 600.0;  ///< seconds for the whole search; then the bracket found so far
  /// The obstacles may be off by the margin too: the lower bound's scenes erode every obstacle
  /// by it (each point of an obstacle moved by at most the margin; robots still move as well).
  bool obstacles = false;
  /// Also, for each robot: the verdict without it (essential or not) and its own margin with
  /// only that robot shrunk (the others where the file puts them).
  bool per_robot = false;
};

/// What a shrunk scene reduces by delta: every robot, or only robot `only_robot`; the obstacles
/// too (eroded) with `obstacles`.
struct Shrink {
  std::optional<std::size_t> only_robot;
  bool obstacles = false;
};

/// One robot's part in a cage (`margin --per-robot`).
struct RobotMargin {
  std::size_t robot = 0;
  /// verify with the robot removed: escapes makes it essential (proven), caged or immobilized
  /// makes it dispensable (the cage holds wherever it goes, as long as it does not overlap the
  /// object), anything else leaves the question open.
  Verdict without = Verdict::Undecided;
  /// Its own margin, the others staying where the file puts them: only this robot's radius
  /// reduced by `lower` keeps the cage proven (at least the common margin); `upper`: this robot
  /// alone moved by it lets the object escape (proven). Both empty for a dispensable robot.
  std::optional<Rational> lower;
  std::optional<Rational> upper;
};

/// Where the shrunk cage gives first: the escape that certified verify found at the smallest
/// shrink it could not prove caged, at its pose closest to a robot along the witness (clearance
/// measured in floating point, for orientation only: the figure proves nothing).
struct CriticalOrientation {
  Rational shrink;         ///< the shrink whose escape this is
  double theta = 0.0;      ///< radians in [0, 2 pi), relative to the file's pose
  double clearance = 0.0;  ///< the least gap to `element` there (floating point)
  std::string element;     ///< the robot it squeezes past, `robots[2]`
};

/// For a scene that escapes: every robot radius grown by `lower` still lets the object escape
/// (certified, with `witness`), so the escape survives any motion of the robots that keeps each
/// centre within `lower` of its place. `upper`: grown by it, verify proves the object caged,
/// immobilized or pinned by a robot overlapping it (`upper_verdict`).
struct EscapeClearance {
  Rational lower{0};
  EscapeWitness witness;
  std::optional<Rational> upper;
  Verdict upper_verdict = Verdict::Undecided;
};

/// What `margin` proves. `lower`: every robot radius reduced by it (robots no larger dropped)
/// leaves the object caged, so any motion of the robots keeping each centre within `lower` of
/// its place in the file keeps it caged. `upper`: a perturbation with every centre moved by at
/// most `upper` from which certified verify proves an escape (`breaking`, with `witness`).
struct MarginReport {
  Verdict verdict = Verdict::Undecided;  ///< verify on the scene itself
  std::optional<Rational> lower;         ///< empty when the scene itself is not proven caged
  VerifyReport lower_proof;              ///< the cage of the scene shrunk by `lower`
  std::optional<Rational> upper;         ///< empty: no breaking perturbation found
  std::optional<Scene> breaking;         ///< the perturbed scene that escapes
  std::optional<EscapeWitness> witness;  ///< its validated escape
  /// `per_robot`: the robot whose own breaking perturbation (it alone moved) gave `upper`, when
  /// it was smaller than every common one (the common upper bound is the smallest found).
  std::optional<std::size_t> upper_robot;
  bool obstacles = false;  ///< the bounds hold for obstacles off by them too
  std::optional<CriticalOrientation> critical;
  std::vector<RobotMargin> robots;           ///< `per_robot` only
  std::optional<EscapeClearance> clearance;  ///< the scene escapes
  std::string note;                          ///< why a bound is missing, or what limited the search
  int verifies = 0;
  /// Of them, those started from an earlier probe's proven arcs (IncrementalVerifier).
  int verifies_from_earlier_arcs = 0;
  /// Of them, those answered by an earlier probe's escape, followed again and validated for the
  /// probe's scene (IncrementalVerifier: no slices at all).
  int verifies_from_earlier_escapes = 0;
  double seconds = 0.0;
};

/// The scene with every robot's radius reduced by `delta` (>= 0); robots of radius at most
/// `delta` are dropped.
Scene shrunk_robots(const Scene& scene, const Rational& delta);

/// The scene shrunk by `delta` as `what` says: radii reduced (robots no larger dropped), and
/// with `what.obstacles` each obstacle replaced by convex pieces inside its erosion by `delta`.
Scene shrunk_scene(const Scene& scene, const Rational& delta, const Shrink& what);

/// The scene with every robot's radius grown by `delta` >= 0.
Scene grown_robots(const Scene& scene, const Rational& delta);

/// The bracket [lower, upper] on the robustness margin of the scene's cage.
MarginReport robustness_margin(const Scene& scene, const MarginOptions& options = {});

}  // namespace cagecheck
