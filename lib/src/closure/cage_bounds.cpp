#include "closure/cage_bounds.hpp"

#include "geometry/exact_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagecheck::detail {
namespace {

// The cage window's half-width in units of how far the start's component reaches at theta = 0.
constexpr double kWindowScale = 1.5;

double upward(const Rational& x) {
  const double d = to_double(x);
  return Rational(d) >= x ? d : std::nextafter(d, std::numeric_limits<double>::infinity());
}

// The outer bound of the orientations: the lifted reach's extremes, rounded outwards. For a
// symmetric object they may be more than a period apart (docs/theory.md, "Orientations reached").
void orientation_range(const LiftedReach& lift, const ArcPartition& partition, CageBounds& report) {
  report.orientation_max =
      lifted_up(partition.arc(lift.highest.first).hi, lift.highest.second, partition);
  report.orientation_min =
      lifted_down(partition.arc(lift.lowest.first).lo, lift.lowest.second, partition);
  // The outer graph always reaches both arcs beside theta = 0 (its sets hold the start pose at
  // every orientation of theirs).
  report.orientation_max = std::max(report.orientation_max, 0.0);
  report.orientation_min = std::min(report.orientation_min, 0.0);
}

}  // namespace

// Only a guess: in a box too small the start's component reaches its edge, the window search
// proves nothing, and whole slices decide. Its lines are at multiples of 2^-20 (doubles, exact in
// interval arithmetic, so that the arrangement compares points cut at the box without exact
// fallbacks), rounded outwards.
std::optional<Window> cage_window(ArcSlices& slices, const KPoint& p0, const Rational& rho,
                                  double& half_width) {
  const ArcSlice& start = slices.slice(0, ArcModel::Inner);
  const auto c = start.arrangement.component_at(p0);
  const SliceSummary& summary = slices.summary(0, ArcModel::Inner);
  if (!c || summary.components[*c].unbounded) return std::nullopt;
  const double reach = std::sqrt(CGAL::to_double(summary.components[*c].farthest_squared));
  const double half = kWindowScale * reach + 0.25 * to_double(rho);
  auto w = window_about(p0, half);
  if (w) half_width = half;
  return w;
}

std::optional<Window> window_about(const KPoint& p0, double half) {
  const double x = CGAL::to_double(p0.x()), y = CGAL::to_double(p0.y());
  if (!(half > 0 && half < 1e6 && std::fabs(x) < 1e6 && std::fabs(y) < 1e6)) return std::nullopt;
  constexpr double kGrid = 0x1p20;
  auto down = [](double v) { return std::floor(v * kGrid) / kGrid; };
  auto up = [](double v) { return std::ceil(v * kGrid) / kGrid; };
  const Window w{KPoint(down(x - half), down(y - half)), KPoint(up(x + half), up(y + half))};
  // The box must hold the start strictly inside (rounding only widens it; checked exactly).
  if (!(w.lo.x() < p0.x() && p0.x() < w.hi.x() && w.lo.y() < p0.y() && p0.y() < w.hi.y()))
    return std::nullopt;
  return w;
}

double start_slice_reach(ArcSlices& slices, const KPoint& p0) {
  FT near = 0;
  const ArcSlice& inner_start = slices.slice(0, ArcModel::Inner);
  if (const auto c = inner_start.arrangement.component_at(p0))
    near = slices.summary(0, ArcModel::Inner).components[*c].farthest_squared;
  const double lower = to_double(sqrt_lower(to_rational(near)));
  return lower > 0 ? std::nextafter(lower, 0.0) : lower;
}

// Caged: no outer component reached is unbounded or reaches the threshold. The arcs reached
// bound the orientations, the components the displacement; the inner graph gives lower bounds.
VerifyReport cage_report(const ArcSearch& outer, const LiftedReach& lift,
                         const ArcPartition& partition, ArcSlices& slices, const KPoint& p0,
                         double window_half_width, VerifyReport report) {
  report.verdict = Verdict::Caged;
  report.arcs = partition.size();
  report.disc_vertices = slices.disc_vertices();
  report.arc_spans = partition.spans(reached_copies(lift, partition));
  CageBounds& cage = report.cage.emplace();
  cage.full_turn = full_turn(lift, partition);
  cage.full_period = cage.full_turn || lift.full_period;
  if (outer.model == ArcModel::Window) cage.window = window_half_width;
  if (!cage.full_turn) {
    orientation_range(lift, partition, cage);
  } else {
    cage.orientation_min = -M_PI;
    cage.orientation_max = M_PI;
  }
  FT far = 0;
  for (const ArcNode& n : outer.nodes) {
    far =
        std::max(far, slices.summary(n.arc, outer.model).components[n.component].farthest_squared);
  }
  cage.max_displacement_upper = upward(sqrt_upper(to_rational(far)));
  // The lower bound from the start slice's inner component alone (every point of it is reached
  // by translating at theta = 0): searching the whole inner graph would cost as much again as
  // the proof.
  cage.max_displacement_lower = start_slice_reach(slices, p0);
  // An isolated start at theta = 0 means the object cannot translate there; it may still turn
  // (a disc in a square hole spins), so it is not called immobilized: only the first-order
  // test in verify() proves that.
  if (!slices.slice(0, outer.model).arrangement.component_at(p0)) {
    report.reason =
        "at its pose the object cannot translate (the start is an isolated point of the "
        "theta = 0 slice); the orientations it can reach are bounded as reported";
  }
  return report;
}

}  // namespace cagecheck::detail
