#include "closure/lifted_reach.hpp"

#include <deque>
#include <limits>
#include <map>

namespace cagecheck::detail {
namespace {

// Absolute slack of a lifted bound: x + sheet T is a sum and a product of doubles of at most
// 8 pi, whose rounding errors stay below 4e-15.
constexpr double kLiftSlack = 1e-14;

// The sheet of neighbour `to` reached from arc `from` at `sheet`: the link from the last arc to
// the first (or to the start slice) crosses the period's end upwards, from the first to the last
// (or from the start slice to the last) downwards.
int sheet_beside(std::size_t from, std::size_t to, int sheet, const ArcPartition& partition) {
  const std::size_t first = partition.order().front();
  const std::size_t last = partition.order().back();
  if (from == 0) return to == last ? sheet - 1 : sheet;
  if (to == 0) return from == last ? sheet + 1 : sheet;
  if (from == last && to == first) return sheet + 1;
  if (from == first && to == last) return sheet - 1;
  return sheet;
}

// A start node's sheet: the start slice and the first arc hold theta = 0 from above, the last
// arc from below (it ends at the period, theta = 0 one period up).
int start_sheet(std::size_t arc, const ArcPartition& partition) {
  return arc != 0 && arc == partition.order().back() ? -1 : 0;
}

// The arc's place in the unrolled sequence of arcs: `sheet` periods up, at its position.
long slot(const SheetArc& a, const ArcPartition& partition) {
  return a.second * static_cast<long>(partition.size()) +
         static_cast<long>(partition.position(a.first));
}

}  // namespace

LiftedReach lifted_reach(const ArcSearch& search, const ArcPartition& partition, ArcGraph& graph) {
  LiftedReach out;
  std::map<std::pair<std::size_t, std::size_t>, int> sheet_of;  // (arc, component) -> sheet
  std::deque<std::pair<ArcNode, int>> queue;
  const auto reach = [&](const ArcNode& n, int sheet) {
    const auto [it, fresh] = sheet_of.emplace(std::make_pair(n.arc, n.component), sheet);
    if (!fresh) {
      if (it->second != sheet) out.loops = true;
      return;
    }
    out.arcs.insert({n.arc, sheet});
    queue.emplace_back(n, sheet);
  };
  for (std::size_t i = 0; i < search.nodes.size(); ++i) {
    if (search.parent[i] < 0) reach(search.nodes[i], start_sheet(search.nodes[i].arc, partition));
  }
  while (!queue.empty() && !out.loops) {
    const auto [n, sheet] = queue.front();
    queue.pop_front();
    for (std::size_t other : partition.neighbours(n.arc)) {
      const bool forward = n.arc < other;
      const auto& ls = forward ? graph.links(n.arc, other, search.model)
                               : graph.links(other, n.arc, search.model);
      for (const ArcLink& l : ls) {
        const std::size_t mine = forward ? l.from_component : l.to_component;
        const std::size_t theirs = forward ? l.to_component : l.from_component;
        if (mine == n.component)
          reach(ArcNode{other, theirs}, sheet_beside(n.arc, other, sheet, partition));
      }
    }
  }
  std::set<std::size_t> quotient;
  for (const SheetArc& a : out.arcs) {
    if (a.first != 0) quotient.insert(a.first);
  }
  out.full_period = quotient.size() == partition.size();
  // The start slice is one orientation at a period's end: it widens nothing.
  bool any = false;
  for (const SheetArc& a : out.arcs) {
    if (a.first == 0) continue;
    if (!any || slot(a, partition) < slot(out.lowest, partition)) out.lowest = a;
    if (!any || slot(a, partition) > slot(out.highest, partition)) out.highest = a;
    any = true;
  }
  return out;
}

double lifted_up(double x, int sheet, const ArcPartition& partition) {
  if (sheet == 0) return x;
  const double period = sheet > 0 ? partition.period_up() : partition.period_down();
  return x + sheet * period + kLiftSlack;
}

double lifted_down(double x, int sheet, const ArcPartition& partition) {
  if (sheet == 0) return x;
  const double period = sheet > 0 ? partition.period_down() : partition.period_up();
  return x + sheet * period - kLiftSlack;
}

bool full_turn(const LiftedReach& lift, const ArcPartition& partition) {
  if (lift.loops) return true;
  if (lift.lowest.first == 0 || lift.highest.first == 0) return false;
  // The lifted arcs are one run of the unrolled sequence (links join neighbours only), which
  // covers the circle once it holds as many arcs as there are over it.
  const long run = slot(lift.highest, partition) - slot(lift.lowest, partition) + 1;
  return run >= static_cast<long>(partition.size()) * partition.symmetry();
}

std::set<SheetArc> reached_copies(const LiftedReach& lift, const ArcPartition& partition) {
  std::set<SheetArc> out;
  const int k = partition.symmetry();
  if (full_turn(lift, partition)) {
    for (std::size_t a : partition.order()) {
      for (int copy = 0; copy < k; ++copy) out.insert({a, copy});
    }
    return out;
  }
  for (const auto& [arc, sheet] : lift.arcs) {
    if (arc != 0) out.insert({arc, ((sheet % k) + k) % k});
  }
  return out;
}

}  // namespace cagecheck::detail
