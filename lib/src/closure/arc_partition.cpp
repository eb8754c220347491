#include "closure/arc_partition.hpp"

#include "closure/object_symmetry.hpp"
#include "geometry/rotation_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cagecheck::detail {

const double kTwoPiUp = std::nextafter(2 * M_PI, std::numeric_limits<double>::infinity());

namespace {
// Slack added to delta so that the validator's own, tighter computation from the same angles
// never exceeds the planner's epsilon.
constexpr double kAngleSlack = 1e-12;
}  // namespace

ArcPartition::ArcPartition(const Rational& rho, int initial_arcs, int symmetry)
    // Over one period, arcs as wide as the whole circle's would be (at least four).
    : rho_(rho),
      initial_arcs_(std::max(4, initial_arcs / std::max(1, symmetry))),
      symmetry_(symmetry) {
  if (symmetry != 1 && symmetry != 2 && symmetry != 4)
    throw std::invalid_argument("ArcPartition: symmetry is 1, 2 or 4");
  arcs_.emplace_back();  // the start slice: theta = 0 exactly, epsilon = 0
}

void ArcPartition::cover_circle(const std::vector<std::pair<double, double>>& start,
                                std::size_t max_arcs) {
  const int n = initial_arcs_;
  const double period = period_up();
  for (int k = 0; k < n; ++k)
    add_arc(period * k / n, k + 1 == n ? period : period * (k + 1) / n, 0);
  index_positions();
  // The start arcs by their low end, those within the period only (a symmetric object's report
  // repeats its arcs once per period, turned).
  std::vector<std::pair<double, double>> within;
  for (const auto& [lo, hi] : start) {
    if (lo < hi && lo >= 0 && hi <= period) within.emplace_back(lo, hi);
  }
  std::sort(within.begin(), within.end());
  // Halving an arc makes two arcs like any refinement's (docs/theory.md, "Starting from earlier
  // arcs"): levels go down while a narrower start arc overlaps, and stop at the arc limit.
  for (;;) {
    std::set<std::size_t> narrower;
    for (std::size_t id : order_) {
      const Arc& a = arcs_[id];
      // The start arcs beginning before a.hi; only those ending after a.lo overlap it.
      const auto end = std::lower_bound(within.begin(), within.end(), std::make_pair(a.hi, 0.0));
      for (auto it = end; it != within.begin();) {
        --it;
        // Beginning a first arc's width before a.lo or earlier, it is at least that wide where
        // it overlaps: not narrower than a (a first arc or a halving of one).
        if (it->first < a.lo - period / n) break;
        if (it->second > a.lo && it->second - it->first < 0.75 * (a.hi - a.lo)) {
          narrower.insert(id);
          break;
        }
      }
    }
    if (narrower.empty() || size() + narrower.size() > max_arcs) break;
    split(narrower);
  }
}

// A new arc: its sample is the exact rotation with the smallest denominator within 1/64 of its
// width from the middle (so inside it, and delta stays near half the width), and epsilon >= rho *
// delta bounds how far any body point moves between the sample and any angle of the arc
// (docs/theory.md, "Over every orientation", Lemma). Epsilon is taken from a bound on delta
// common to the level, (1/2 + 1/64) of its nominal width with slack, so that all arcs of a level
// model their robots with the same radii; the arc's own delta is checked against it and used
// instead if larger.
std::size_t ArcPartition::add_arc(double lo, double hi, int level) {
  Arc a;
  a.lo = lo;
  a.hi = hi;
  a.level = level;
  const double width = hi - lo;
  a.sample = rotation_near(lo + 0.5 * width, std::clamp(width / 64, 1e-15, 0.1));
  const double nominal = period_up() / initial_arcs_ / std::ldexp(1.0, level);
  const double level_delta = (0.5 + 1.0 / 64) * nominal * (1 + 1e-9) + kAngleSlack;
  double delta = std::max(hi - a.sample.angle_lower, a.sample.angle_upper - lo);
  delta = std::nextafter(delta + kAngleSlack, std::numeric_limits<double>::infinity());
  const double bound = std::max(delta, level_delta);
  a.epsilon = rho_ * Rational(bound);
  // A rotation just beyond the bound, its angle proven at least the bound (arcs of one level
  // share it, hence their robot shapes).
  const ExactRotation spread =
      rotation_near(bound * (1 + 0x1p-9), std::clamp(bound * 0x1p-10, 1e-15, 0.1));
  if (spread.angle_lower >= bound && spread.angle_upper <= kMaxCoreSpread) a.spread = spread;
  arcs_.push_back(std::move(a));
  order_.push_back(arcs_.size() - 1);
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t x, std::size_t y) { return arcs_[x].lo < arcs_[y].lo; });
  return arcs_.size() - 1;
}

void ArcPartition::split(const std::set<std::size_t>& ids) {
  for (std::size_t id : ids) {
    const auto at = std::find(order_.begin(), order_.end(), id);
    // A retired or unknown id is a caller's bug: refuse it before anything changes.
    if (at == order_.end())
      throw std::logic_error("ArcPartition::split: arc " + std::to_string(id) + " is not current");
  }
  for (std::size_t id : ids) {
    const double lo = arcs_[id].lo;
    const double hi = arcs_[id].hi;
    const int level = arcs_[id].level + 1;
    order_.erase(std::find(order_.begin(), order_.end(), id));
    const double mid = lo + 0.5 * (hi - lo);
    add_arc(lo, mid, level);
    add_arc(mid, hi, level);
  }
  index_positions();
}

void ArcPartition::index_positions() {
  position_.clear();
  for (std::size_t i = 0; i < order_.size(); ++i) position_[order_[i]] = i;
}

std::vector<std::size_t> ArcPartition::neighbours(std::size_t id) const {
  const std::size_t n = order_.size();
  if (id == 0) return {order_.front(), order_.back()};
  const std::size_t p = position_.at(id);
  std::vector<std::size_t> out{order_[(p + n - 1) % n], order_[(p + 1) % n]};
  if (p == 0 || p + 1 == n) out.push_back(0);
  return out;
}

ArcPartition::ReachedRun ArcPartition::reached_run(const std::set<std::size_t>& reached) const {
  const std::size_t n = order_.size();
  ReachedRun run;
  run.full = reached.size() == n;
  while (run.forward < n && reached.count(order_[run.forward])) ++run.forward;
  while (run.backward < n - run.forward && reached.count(order_[n - 1 - run.backward]))
    ++run.backward;
  return run;
}

std::vector<ArcSpan> ArcPartition::spans(const std::set<std::pair<std::size_t, int>>& reached,
                                         const std::set<std::size_t>& unresolved) const {
  std::vector<ArcSpan> out;
  const std::size_t n = order_.size();
  out.reserve(n * static_cast<std::size_t>(symmetry_));
  for (int turn = 0; turn < symmetry_; ++turn) {
    const double shift = turn * 2 * M_PI / symmetry_;
    for (std::size_t i = 0; i < n; ++i) {
      const Arc& a = arcs_[order_[i]];
      out.push_back(ArcSpan{a.lo + shift, a.hi + shift,
                            turned_by_symmetry(a.sample, symmetry_, turn),
                            reached.count({order_[i], turn}) > 0, unresolved.count(order_[i]) > 0});
    }
  }
  return out;
}

double ArcPartition::width(const std::set<std::size_t>& arcs) const {
  double total = 0;
  for (std::size_t id : arcs) total += arcs_[id].hi - arcs_[id].lo;
  return total;
}

Unresolved ArcPartition::finest() const {
  double width = std::numeric_limits<double>::infinity();
  Rational eps = 0;
  for (std::size_t id : order_) {
    if (arcs_[id].hi - arcs_[id].lo < width) {
      width = arcs_[id].hi - arcs_[id].lo;
      eps = arcs_[id].epsilon;
    }
  }
  return Unresolved{width, to_double(eps), false};
}

}  // namespace cagecheck::detail
