// The robustness margin of a cage (docs/theory.md, "How good is a cage: the robustness margin"):
// a lower bound proven by certified verify on the scene with every robot shrunk (bisection), an
// upper bound by a concrete perturbation that certified verify proves escaping.
#include <cagecheck/quality/robustness_margin.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace cagecheck {
namespace {

// A rational vector of length at most 1 near the direction (x, y): doubles only choose it, its
// length is checked exactly.
Point2 unit_direction(double x, double y) {
  const double n = std::hypot(x, y);
  if (!(n > 0)) return Point2{Rational(1), Rational(0)};
  constexpr double kGrid = 1048576;
  Point2 u{Rational(std::round(x / n * kGrid) / kGrid),
           Rational(std::round(y / n * kGrid) / kGrid)};
  const Rational shrink(1048575, 1048576);
  while (u.x * u.x + u.y * u.y > 1) u = Point2{u.x * shrink, u.y * shrink};
  return u;
}

// A perturbation: each robot's centre moved by delta times its direction (length <= 1).
using Directions = std::vector<Point2>;

Scene moved(const Scene& scene, const Directions& d, const Rational& delta) {
  Scene out = scene;
  for (std::size_t i = 0; i < out.robots.size(); ++i) {
    out.robots[i].center =
        Point2{out.robots[i].center.x + delta * d[i].x, out.robots[i].center.y + delta * d[i].y};
  }
  return out;
}

// The perturbations tried for an upper bound, the likeliest first: every robot moved straight
// away from the reference point, then each robot alone in one of eight directions.
std::vector<Directions> candidate_perturbations(const Scene& scene) {
  const std::size_t n = scene.robots.size();
  std::vector<Directions> out;
  Directions outward;
  for (const Robot& r : scene.robots) {
    outward.push_back(unit_direction(to_double(r.center.x - scene.reference.x),
                                     to_double(r.center.y - scene.reference.y)));
  }
  out.push_back(outward);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 8; ++k) {
      Directions one(n, Point2{Rational(0), Rational(0)});
      one[i] = unit_direction(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
      out.push_back(one);
    }
  }
  return out;
}

class MarginSearch {
 public:
  MarginSearch(const Scene& scene, const MarginOptions& options)
      : scene_(scene), options_(options), started_(std::chrono::steady_clock::now()) {}

  MarginReport run() {
    const VerifyReport start = check(scene_);
    report_.verdict = start.verdict;
    if (!proves_closure(start.verdict)) {
      report_.note = start.verdict == Verdict::Escapes
                         ? "the object escapes: there is no cage to measure"
                         : "the scene itself is not proven caged (" +
                               std::string(verdict_name(start.verdict)) + "): no lower bound";
      return finish();
    }
    report_.lower = Rational(0);
    report_.lower_proof = start;
    const Rational unproven = lower_bound();
    if (report_.note.empty() && !scene_.robots.empty()) upper_bound(unproven);
    return finish();
  }

 private:
  VerifyReport check(const Scene& s) {
    ++report_.verifies;
    return verify(s, options_.verify);
  }

  bool out_of_time() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
           options_.time_budget;
  }

  Rational largest_radius() const {
    Rational largest = 0;
    for (const Robot& r : scene_.robots) largest = std::max(largest, r.radius);
    return largest;
  }

  MarginReport finish() {
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    return report_;
  }

  // Bisection between 0 (the scene's own cage) and the largest radius (every robot dropped);
  // returns the smallest shrink not proven to keep the cage.
  Rational lower_bound() {
    const Rational largest = largest_radius();
    if (largest == 0) return largest;
    if (const VerifyReport all = check(shrunk_robots(scene_, largest));
        proves_closure(all.verdict)) {
      report_.lower = largest;
      report_.lower_proof = all;
      report_.note = "every robot may be dropped: the obstacles alone cage the object";
      return largest;
    }
    Rational lo = 0, hi = largest;
    for (int step = 0; step < options_.steps; ++step) {
      if (out_of_time()) {
        report_.note =
            "the time budget ended the bisection after " + std::to_string(step) + " steps";
        break;
      }
      const Rational mid = (lo + hi) / 2;
      const VerifyReport r = check(shrunk_robots(scene_, mid));
      if (proves_closure(r.verdict)) {
        lo = mid;
        report_.lower_proof = r;
      } else {
        hi = mid;
      }
    }
    report_.lower = lo;
    return hi;
  }

  // The first perturbation of candidate_perturbations() that escapes at delta, if any.
  std::optional<std::size_t> breaking_at(const std::vector<Directions>& candidates,
                                         const Rational& delta, std::size_t first = 0,
                                         std::size_t count = SIZE_MAX) {
    for (std::size_t c = first; c < candidates.size() && c - first < count; ++c) {
      if (out_of_time()) return std::nullopt;
      const Scene s = moved(scene_, candidates[c], delta);
      const VerifyReport r = check(s);  // invalid when a robot moved into the object
      if (r.verdict == Verdict::Escapes && r.witness) {
        report_.upper = delta;
        report_.breaking = s;
        report_.witness = r.witness;
        return c;
      }
    }
    return std::nullopt;
  }

  // Perturbations of growing size from the first shrink not proven, doubling up to twice the
  // largest radius; the first that escapes is then bisected down (its own directions only).
  void upper_bound(const Rational& unproven) {
    const std::vector<Directions> candidates = candidate_perturbations(scene_);
    const Rational largest = largest_radius();
    Rational below = *report_.lower;
    std::optional<std::size_t> found;
    for (Rational delta = std::max(unproven, Rational(largest / 1024)); delta <= 2 * largest;
         delta *= 2) {
      if ((found = breaking_at(candidates, delta))) break;
      below = delta;
      if (out_of_time()) break;
    }
    if (!found) {
      report_.note = out_of_time()
                         ? "the time budget ended the search for a breaking perturbation"
                         : "no breaking perturbation found (every robot moved up to twice the "
                           "largest radius, outwards or alone in eight directions)";
      return;
    }
    Rational above = *report_.upper;
    for (int step = 0; step < options_.steps && !out_of_time(); ++step) {
      const Rational mid = (below + above) / 2;
      if (breaking_at(candidates, mid, *found, 1)) {
        above = mid;
      } else {
        below = mid;
      }
    }
  }

  const Scene& scene_;
  MarginOptions options_;
  std::chrono::steady_clock::time_point started_;
  MarginReport report_;
};

}  // namespace

Scene shrunk_robots(const Scene& scene, const Rational& delta) {
  Scene out = scene;
  out.robots.clear();
  for (const Robot& r : scene.robots) {
    if (r.radius > delta) out.robots.push_back(Robot{r.center, r.radius - delta});
  }
  return out;
}

MarginReport robustness_margin(const Scene& scene, const MarginOptions& options) {
  return MarginSearch(scene, options).run();
}

}  // namespace cagecheck
