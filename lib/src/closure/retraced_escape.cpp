#include "closure/retraced_escape.hpp"

#include "closure/escape_planner.hpp"
#include "closure/float_model.hpp"
#include "closure/planned_witness.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cagecheck::detail {
namespace {

// As many poses as the sampling planner's witnesses may have (escape_shortcuts.cpp).
constexpr std::size_t kMaxRetracedPoses = 5000;
// The clearance the push aims for, in units of rho: the sampling planner's margin.
constexpr double kTarget = 1.0 / 200;
// Sweeps of pushes, and clearance evaluations in all, before the path is given up.
constexpr int kSweeps = 60;
constexpr int kWindow = 6;
constexpr long kEvaluations = 40000;

// A pose of the path with its angle as a length: a = rho * theta, so that a step of the same
// size in any coordinate moves no point of the object farther than about that step.
struct PathPose {
  double x, y, a;
};

double spacing(const PathPose& p, const PathPose& q) {
  return std::hypot(q.x - p.x, q.y - p.y) + std::fabs(q.a - p.a);
}

class Push {
 public:
  Push(const FloatModel& model, double rho) : model_(model), rho_(rho), step_(rho / 32) {}

  double clearance(const PathPose& p) {
    ++evaluations_;
    return model_.clearance_at({p.x, p.y}, p.a / rho_, rho_);
  }
  long evaluations() const { return evaluations_; }

  // Poses inserted so that neighbours are at most a step apart.
  std::vector<PathPose> dense(const std::vector<PathPose>& path) const {
    std::vector<PathPose> out{path.front()};
    for (std::size_t i = 1; i < path.size(); ++i) {
      const PathPose& p = path[i - 1];
      const PathPose& q = path[i];
      const int n = std::min(4000, static_cast<int>(std::ceil(spacing(p, q) / step_)));
      for (int k = 1; k <= n; ++k) {
        const double t = static_cast<double>(k) / n;
        out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.a + t * (q.a - p.a)});
      }
    }
    return out;
  }

  // One sweep: each inner pose short of `target` is to move up its clearance's gradient by what
  // it lacks (at most `reach`); those moves are spread along the path (a few passes of a
  // [1/4, 1/2, 1/4] average), so that a stretch of the path moves together rather than one pose
  // against its neighbours, and applied; then every inner pose moves a twentieth of the way
  // towards its neighbours' middle (the band's tension, which keeps the poses spread). The least
  // clearance of the inner poses before the sweep.
  double sweep(std::vector<PathPose>& path, double target, double reach) {
    double least = HUGE_VAL;
    const double e = 1e-4 * rho_;
    std::vector<PathPose> moves(path.size(), PathPose{0, 0, 0});
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const PathPose& p = path[k];
      const double c = clearance(p);
      least = std::min(least, c);
      if (c >= target) continue;
      const double gx = clearance({p.x + e, p.y, p.a}) - clearance({p.x - e, p.y, p.a});
      const double gy = clearance({p.x, p.y + e, p.a}) - clearance({p.x, p.y - e, p.a});
      const double ga = clearance({p.x, p.y, p.a + e}) - clearance({p.x, p.y, p.a - e});
      const double g = std::sqrt(gx * gx + gy * gy + ga * ga);
      if (!(g > 0)) continue;
      const double move = std::min(target - c, reach) / g;
      moves[k] = {move * gx, move * gy, move * ga};
    }
    for (int pass = 0; pass < 4; ++pass) {
      std::vector<PathPose> spread = moves;
      for (std::size_t k = 1; k + 1 < path.size(); ++k) {
        const PathPose& l = moves[k - 1];
        const PathPose& m = moves[k];
        const PathPose& r = moves[k + 1];
        spread[k] = {(l.x + r.x) / 4 + m.x / 2, (l.y + r.y) / 4 + m.y / 2,
                     (l.a + r.a) / 4 + m.a / 2};
      }
      spread.front() = spread.back() = PathPose{0, 0, 0};
      moves = std::move(spread);
    }
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      PathPose& p = path[k];
      p = {p.x + 2 * moves[k].x, p.y + 2 * moves[k].y, p.a + 2 * moves[k].a};
    }
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const PathPose& l = path[k - 1];
      const PathPose& r = path[k + 1];
      PathPose& p = path[k];
      p = {p.x + 0.05 * ((l.x + r.x) / 2 - p.x), p.y + 0.05 * ((l.y + r.y) / 2 - p.y),
           p.a + 0.05 * ((l.a + r.a) / 2 - p.a)};
    }
    return least;
  }

 private:
  const FloatModel& model_;
  double rho_;
  double step_;
  long evaluations_ = 0;
};

// The ceiling about the start in doubles: a pose p (relative to the reference point) is below
// it when up . p <= level. Poses above are moved straight down onto it.
struct FloatCeiling {
  double ux, uy, level;
  void hold(std::vector<PathPose>& path) const {
    const double u2 = ux * ux + uy * uy;
    for (std::size_t k = 1; k < path.size(); ++k) {  // the start stays where it is
      PathPose& p = path[k];
      const double over = ux * p.x + uy * p.y - level;
      if (over > 0) p = {p.x - over * ux / u2, p.y - over * uy / u2, p.a};
    }
  }
};

}  // namespace

std::optional<EscapeWitness> retraced_escape(const Scene& scene, const EscapeWitness& earlier,
                                             const Deadline& deadline,
                                             const std::optional<Ceiling>& ceiling) {
  if (earlier.poses.size() < 2) return std::nullopt;
  FloatModel model = float_model_of(scene);
  const double rho = model.rho;
  if (!(rho > 0)) return std::nullopt;
  std::vector<PathPose> path;
  for (const WitnessPose& p : earlier.poses)
    path.push_back({to_double(p.position.x - scene.reference.x),
                    to_double(p.position.y - scene.reference.y), rho * p.theta});
  std::optional<FloatCeiling> below;
  if (ceiling) {
    const Point2& u = ceiling->up;
    const Rational level = ceiling->level - (u.x * scene.reference.x + u.y * scene.reference.y);
    // A hair under the ceiling: the exact poses are placed near the plan, and held under it
    // exactly afterwards (followed_escape).
    below =
        FloatCeiling{to_double(u.x), to_double(u.y),
                     to_double(level) - 1e-9 * rho * std::hypot(to_double(u.x), to_double(u.y))};
    below->hold(path);
  }
  Push push(model, rho);
  if (!(push.clearance(path.front()) > 0) || !(push.clearance(path.back()) > 0))
    return std::nullopt;
  path = push.dense(path);
  const double target = kTarget * rho;
  // The best path so far (by its least clearance); the reach shrinks whenever a sweep gains
  // less than a hundredth of what is still missing (near a pinch the pushes overshoot).
  std::vector<PathPose> best = path;
  double least = -HUGE_VAL;
  double reach = rho / 64;
  double window = -HUGE_VAL;  // the least clearance kWindow sweeps ago
  for (int s = 0; s < kSweeps && push.evaluations() < kEvaluations; ++s) {
    deadline.check();
    // Given up when the last kWindow sweeps closed less than a tenth of what was missing: a
    // path that has to change its way (turn the other way, pass a robot on its other side)
    // does not come free by pushing, and a cage never does.
    if (s % kWindow == 0) {
      if (s > 0 && least - window < 0.1 * (target - window)) break;
      window = least;
    }
    std::vector<PathPose> before = path;
    const double now = push.sweep(path, target, reach);
    if (now > least) {
      if (now - least < 0.01 * (target - now)) reach *= 0.7;
      least = now;
      best = std::move(before);
    } else {
      reach *= 0.7;
    }
    if (least >= target) break;
    path = push.dense(path);
    if (below) below->hold(path);
  }
  path = std::move(best);
  if (!(least > 0)) return std::nullopt;
  std::vector<PlannedPose> planned;
  for (const PathPose& p : path) planned.push_back({p.x, p.y, p.a / rho});
  // The margin only sets how near the plan the exact poses are placed (a hundredth of it).
  EscapePlanner clearances(std::move(model), rho, std::min(least, target) / 4);
  return witness_from_plan(scene, clearances, planned, kMaxRetracedPoses, deadline);
}

EscapeWitness held_under(EscapeWitness witness, const Ceiling& ceiling) {
  const Point2& up = ceiling.up;
  const Rational up2 = up.x * up.x + up.y * up.y;
  for (WitnessPose& pose : witness.poses) {
    const Rational over = up.x * pose.position.x + up.y * pose.position.y - ceiling.level;
    if (over > 0) {
      pose.position =
          Point2{pose.position.x - over * up.x / up2, pose.position.y - over * up.y / up2};
    }
  }
  return witness;
}

std::optional<EscapeWitness> followed_escape(const Scene& scene, const WitnessValidator& validator,
                                             const EscapeWitness& earlier, bool follow,
                                             const std::optional<Ceiling>& ceiling,
                                             const Deadline& deadline) {
  const auto passed = [&](EscapeWitness w) -> std::optional<EscapeWitness> {
    if (ceiling) w = held_under(std::move(w), *ceiling);
    if (validator.check(w).valid) return w;
    return std::nullopt;
  };
  if (auto w = passed(earlier)) return w;
  if (!follow) return std::nullopt;
  // Its steps sized by this scene's clearances: a turn near a robot that has grown needs shorter
  // steps than the one it was found with.
  try {
    if (std::optional<EscapeWitness> w = retraced_escape(scene, earlier, deadline, ceiling))
      return passed(std::move(*w));
  } catch (const TimeLimitReached&) {
  }
  return std::nullopt;
}

}  // namespace cagecheck::detail
