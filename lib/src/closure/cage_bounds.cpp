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

// The reached arcs form one cyclic run holding the first and last arcs: its two ends. For a
// symmetric object the run lifts to the same range of real orientations: a motion from the start
// turns continuously, so while it stays in a run that is not the whole period it stays in the
// run's copy about theta = 0 (docs/theory.md, "Symmetric objects").
void orientation_range(const std::set<std::size_t>& reached, const ArcPartition& partition,
                       CageBounds& report) {
  const std::vector<std::size_t>& order = partition.order();
  const ArcPartition::ReachedRun run = partition.reached_run(reached);
  // The outer graph always reaches both arcs beside theta = 0 (its sets hold the start pose at
  // every orientation of theirs): each part of the run holds at least its first arc.
  const std::size_t e = std::max<std::size_t>(run.forward, 1) - 1;
  const std::size_t b = order.size() - std::max<std::size_t>(run.backward, 1);
  report.orientation_max = partition.arc(order[e]).hi;
  // Below theta = 0 the run's arcs lie one period down (the whole circle, or the symmetry's).
  report.orientation_min = std::nextafter(partition.arc(order[b]).lo - partition.period_up(),
                                          -std::numeric_limits<double>::infinity());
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
  const double x = CGAL::to_double(p0.x()), y = CGAL::to_double(p0.y());
  if (!(half > 0 && half < 1e6 && std::fabs(x) < 1e6 && std::fabs(y) < 1e6)) return std::nullopt;
  constexpr double kGrid = 0x1p20;
  auto down = [](double v) { return std::floor(v * kGrid) / kGrid; };
  auto up = [](double v) { return std::ceil(v * kGrid) / kGrid; };
  const Window w{KPoint(down(x - half), down(y - half)), KPoint(up(x + half), up(y + half))};
  // The box must hold the start strictly inside (rounding only widens it; checked exactly).
  if (!(w.lo.x() < p0.x() && p0.x() < w.hi.x() && w.lo.y() < p0.y() && p0.y() < w.hi.y()))
    return std::nullopt;
  half_width = half;
  return w;
}

// Caged: no outer component reached is unbounded or reaches the threshold. The arcs reached
// bound the orientations, the components the displacement; the inner graph gives lower bounds.
VerifyReport cage_report(const ArcSearch& outer, const ArcPartition& partition, ArcSlices& slices,
                         const KPoint& p0, double window_half_width, VerifyReport report) {
  const std::set<std::size_t> reached = outer.arcs();
  report.verdict = Verdict::Caged;
  report.arcs = partition.size();
  report.disc_vertices = slices.disc_vertices();
  report.arc_spans = partition.spans(reached);
  CageBounds& cage = report.cage.emplace();
  cage.full_turn = reached.size() == partition.size();
  if (outer.model == ArcModel::Window) cage.window = window_half_width;
  if (!cage.full_turn) {
    orientation_range(reached, partition, cage);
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
  FT near = 0;
  const ArcSlice& inner_start = slices.slice(0, ArcModel::Inner);
  if (const auto c = inner_start.arrangement.component_at(p0))
    near = slices.summary(0, ArcModel::Inner).components[*c].farthest_squared;
  cage.max_displacement_lower = to_double(sqrt_lower(to_rational(near)));
  if (cage.max_displacement_lower > 0) {
    cage.max_displacement_lower = std::nextafter(cage.max_displacement_lower, 0.0);
  }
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
