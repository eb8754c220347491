#include "closure/bounds_tightening.hpp"

#include "geometry/exact_bounds.hpp"

#include <cmath>
#include <limits>

namespace cagecheck::detail {
namespace {

// Towards zero by a few units in the last place: a lower bound claims no more than is proven.
double inward(double x) {
  for (int i = 0; i < 2; ++i) x = std::nextafter(x, 0.0);
  return x;
}

// The start slice stands for the two arcs that hold theta = 0.
void add_arc(std::size_t arc, const ArcPartition& partition, std::set<std::size_t>& out) {
  if (arc != 0) {
    out.insert(arc);
    return;
  }
  for (std::size_t m : partition.neighbours(0)) out.insert(m);
}

}  // namespace

void add_reached_bounds(const ArcSearch& inner, const ArcPartition& partition, ArcSlices& slices,
                        CageBounds& cage) {
  CageBounds::ReachedOrientations reached;
  const std::vector<std::size_t>& order = partition.order();
  const std::size_t n = order.size();
  const ArcPartition::ReachedRun run = partition.reached_run(inner.arcs());
  // Every orientation of a reached arc is reachable: its inner set lies in F(theta) for all of
  // them, so the object turns across the arc where it is. The reached arcs form one run about
  // theta = 0 (links join neighbours only). For a symmetric object a run of the whole period
  // reaches every placement: each orientation, up to a turn by the period, which places the
  // object on the same set (docs/theory.md, "Symmetric objects").
  if (run.full) {
    reached.full_turn = true;
    reached.min = -M_PI;  // the double M_PI lies below pi: inside the circle, as claimed
    reached.max = M_PI;
  } else {
    if (run.forward > 0) reached.max = inward(partition.arc(order[run.forward - 1]).hi);
    // 2 M_PI is below 2 pi (and 2 M_PI / k below the period): lo minus it is nearer zero than
    // the true angle, as a lower bound must be.
    if (run.backward > 0)
      reached.min = inward(partition.arc(order[n - run.backward]).lo - partition.period_down());
    reached.max = std::max(reached.max, 0.0);
    reached.min = std::min(reached.min, 0.0);
  }
  cage.orientations_lower = reached;
  // Every point of a reached inner component is reachable (at every orientation of its arc),
  // its vertices included: touching is allowed.
  FT far = 0;
  for (const ArcNode& node : inner.nodes)
    far = std::max(
        far, slices.summary(node.arc, inner.model).components[node.component].farthest_squared);
  const double lower = inward(to_double(sqrt_lower(to_rational(far))));
  cage.max_displacement_lower = std::max(cage.max_displacement_lower, std::max(lower, 0.0));
}

double displacement_gap(const CageBounds& cage) {
  if (!(cage.max_displacement_upper > 0)) return 0;
  return (cage.max_displacement_upper - cage.max_displacement_lower) / cage.max_displacement_upper;
}

double orientation_gap(const CageBounds& cage) {
  if (!cage.orientations_lower) return 1;
  const CageBounds::ReachedOrientations& r = *cage.orientations_lower;
  const double lower = r.full_turn ? 2 * M_PI : r.max - r.min;
  const double upper = cage.full_turn ? 2 * M_PI : cage.orientation_max - cage.orientation_min;
  if (!(upper > 0)) return 0;
  return std::max(0.0, (upper - lower) / upper);
}

std::set<std::size_t> arcs_to_tighten(const ArcSearch& outer, const ArcSearch& inner,
                                      const ArcPartition& partition, ArcSlices& slices,
                                      const CageBounds& cage, double tolerance) {
  std::set<std::size_t> out;
  if (displacement_gap(cage) > tolerance) {
    // Doubles only choose the arcs: the bounds themselves come from the exact slices.
    const double target = cage.max_displacement_lower / (1 - tolerance);
    const double target_squared = target * target;
    for (const ArcNode& node : outer.nodes) {
      const FT& far =
          slices.summary(node.arc, outer.model).components[node.component].farthest_squared;
      if (CGAL::to_double(far) > target_squared) add_arc(node.arc, partition, out);
    }
  }
  if (orientation_gap(cage) > tolerance) {
    const std::set<std::size_t> below = inner.arcs();
    for (std::size_t arc : outer.arcs()) {
      if (!below.count(arc)) add_arc(arc, partition, out);
    }
  }
  return out;
}

}  // namespace cagecheck::detail
