#include "closure/arc_graph.hpp"

#include "closure/hull_links.hpp"

#include <cagecheck/geometry/number_text.hpp>

#include <algorithm>
#include <optional>

namespace cagecheck::detail {

std::set<std::size_t> ArcSearch::arcs() const {
  std::set<std::size_t> out;
  for (const ArcNode& n : nodes) {
    if (n.arc != 0) out.insert(n.arc);
  }
  return out;
}

// Points shared by components of two neighbouring slices (one sweep of both boundaries).
const std::vector<ArcLink>& ArcGraph::links(std::size_t a, std::size_t b, ArcModel model) {
  const auto key = std::make_tuple(a, b, model);
  if (auto it = links_.find(key); it != links_.end()) return it->second;
  const ArcSlice& sa = slices_.slice(a, model);
  const ArcSlice& sb = slices_.slice(b, model);
  deadline_.check();
  ++made_;
  if (through_hulls_ && !is_inner(model)) {
    if (auto through = hull_links(sa, sb, deadline_)) return settled(key, std::move(*through));
  }
  const CoverArrangement both(sa.boundary, sb.boundary, deadline_);
  const ComponentLookup in_a = [&](const KPoint& p) { return sa.arrangement.component_at(p); };
  const ComponentLookup in_b = [&](const KPoint& p) { return sb.arrangement.component_at(p); };
  return settled(key, overlay_links(both.shared_points(), in_a, in_b, !is_inner(model)));
}

std::vector<ArcLink> overlay_links(const std::vector<SharedPoint>& points,
                                   const ComponentLookup& in_a, const ComponentLookup& in_b,
                                   bool outer) {
  std::vector<ArcLink> out;
  // Only what was located is kept: a point that fails does not speak for the other points of its
  // overlay component (it once did, and every link of that component was skipped).
  std::map<std::size_t, std::size_t> map_a, map_b;
  const auto located = [&](std::map<std::size_t, std::size_t>& map, std::size_t overlay,
                           const ComponentLookup& lookup, const KPoint& p, const char* slice) {
    if (const auto it = map.find(overlay); it != map.end()) return std::optional(it->second);
    const std::optional<std::size_t> c = lookup(p);
    if (c) {
      map.emplace(overlay, *c);
    } else if (outer) {
      throw ProofInconsistency(std::string("a point shared by two neighbouring arcs' outer slices "
                                           "lies in no component of ") +
                               slice + " (" + number_text(CGAL::to_double(p.x())) + ", " +
                               number_text(CGAL::to_double(p.y())) + ")");
    }
    return c;
  };
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (const SharedPoint& sp : points) {
    const auto ca = located(map_a, sp.component0, in_a, sp.point, "the first");
    const auto cb = located(map_b, sp.component1, in_b, sp.point, "the second");
    if (!ca || !cb) continue;
    if (seen.insert({*ca, *cb}).second) out.push_back(ArcLink{*ca, *cb, sp.point});
  }
  return out;
}

void require_still_caged(const ArcSearch& finer) {
  if (!finer.start_found)
    throw ProofInconsistency("a finer outer graph of a proven cage lost its start");
  if (finer.escaping_node >= 0)
    throw ProofInconsistency("a finer outer graph of a proven cage reaches an escaping component");
}

void require_inside_cage(const ArcSearch& inner) {
  if (inner.escaping_node >= 0)
    throw ProofInconsistency("the inner graph reaches beyond a proven cage");
}

// Keeps the links of (a, b, model) and drops what they settle.
const std::vector<ArcLink>& ArcGraph::settled(const LinkKey& key, std::vector<ArcLink> links) {
  const std::vector<ArcLink>& kept = links_.emplace(key, std::move(links)).first->second;
  const auto [a, b, model] = key;
  if (drop_settled_) {
    drop_if_settled(a, model);
    drop_if_settled(b, model);
  }
  return kept;
}

ArcSearch ArcGraph::search(ArcModel model, const KPoint& start, Extent extent, const FarHook* far) {
  const std::size_t made_before = made_;
  bool far_called = false;
  ArcSearch s;
  s.model = model;
  std::map<std::pair<std::size_t, std::size_t>, long> id;
  auto visit = [&](std::size_t arc, std::size_t component, long parent, const KPoint& via) {
    if (id.count({arc, component})) return;
    id[{arc, component}] = static_cast<long>(s.nodes.size());
    s.nodes.push_back(ArcNode{arc, component});
    s.parent.push_back(parent);
    s.via.push_back(via);
    if (s.escaping_node < 0 && slices_.summary(arc, model).escaping[component]) {
      s.escaping_node = static_cast<long>(s.nodes.size()) - 1;
    }
  };
  if (const auto c = slices_.slice(0, model).arrangement.component_at(start)) {
    visit(0, *c, -1, start);
  } else if (!is_inner(model)) {
    // An isolated free start (a grasp at theta = 0): any motion starts by turning, inside the
    // arcs that hold theta = 0.
    for (std::size_t arc : {partition_.order().front(), partition_.order().back()}) {
      if (const auto c2 = slices_.slice(arc, model).arrangement.component_at(start))
        visit(arc, *c2, -1, start);
    }
  }
  s.start_found = !s.nodes.empty();
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (extent == Extent::FirstEscape && s.escaping_node >= 0) break;
    if (far && !far_called && made_ - made_before >= far->after) {
      far_called = true;
      far->then();
    }
    const ArcNode n = s.nodes[i];
    for (std::size_t other : partition_.neighbours(n.arc)) {
      const bool forward = n.arc < other;
      const auto& ls = forward ? links(n.arc, other, model) : links(other, n.arc, model);
      for (const ArcLink& l : ls) {
        const std::size_t mine = forward ? l.from_component : l.to_component;
        const std::size_t theirs = forward ? l.to_component : l.from_component;
        if (mine == n.component) visit(other, theirs, static_cast<long>(i), l.point);
      }
    }
  }
  return s;
}

void ArcGraph::forget(const std::set<std::size_t>& arcs) {
  for (auto it = links_.begin(); it != links_.end();) {
    if (arcs.count(std::get<0>(it->first)) || arcs.count(std::get<1>(it->first))) {
      it = links_.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<std::pair<std::size_t, std::size_t>> ArcGraph::unmade_links(ArcModel model) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  const auto add = [&](std::size_t x, std::size_t y) {
    const std::pair<std::size_t, std::size_t> pair(std::min(x, y), std::max(x, y));
    if (!links_.count(std::make_tuple(pair.first, pair.second, model)) && seen.insert(pair).second)
      out.push_back(pair);
  };
  for (std::size_t m : partition_.neighbours(0)) add(0, m);
  for (std::size_t arc : partition_.order()) {
    for (std::size_t m : partition_.neighbours(arc)) add(arc, m);
  }
  return out;
}

void ArcGraph::adopt_links(std::size_t a, std::size_t b, ArcModel model,
                           std::vector<ArcLink> links) {
  const auto key = std::make_tuple(a, b, model);
  if (!links_.count(key)) settled(key, std::move(links));
}

void ArcGraph::drop_if_settled(std::size_t arc, ArcModel model) {
  if (arc == 0 || !slices_.holds(arc, model)) return;
  const std::vector<std::size_t> beside = partition_.neighbours(arc);
  if (std::find(beside.begin(), beside.end(), 0) != beside.end()) return;
  for (std::size_t other : beside) {
    if (!links_.count(std::make_tuple(std::min(arc, other), std::max(arc, other), model))) return;
  }
  slices_.drop_geometry(arc, model);
}

void ArcGraph::add_with_neighbours(std::size_t arc, std::set<std::size_t>& out) const {
  // The start slice stands for the two arcs that hold theta = 0.
  const std::vector<std::size_t> around =
      arc == 0 ? partition_.neighbours(0) : std::vector<std::size_t>{arc};
  for (std::size_t r : around) {
    out.insert(r);
    for (std::size_t m : partition_.neighbours(r)) {
      if (m != 0) out.insert(m);
    }
  }
}

bool ArcGraph::escaping(const ArcNode& n) {
  return slices_.summary(n.arc, ArcModel::Outer).escaping[n.component] != 0;
}

std::set<std::size_t> ArcGraph::leak_arcs(const ArcSearch& outer) {
  std::set<std::size_t> out;
  std::set<std::size_t> reached, bounded;
  for (const ArcNode& n : outer.nodes) {
    reached.insert(n.arc);
    if (!escaping(n)) bounded.insert(n.arc);
  }
  for (std::size_t arc : reached) {
    if (!bounded.count(arc)) add_with_neighbours(arc, out);
  }
  for (const ArcNode& n : outer.nodes) {
    if (escaping(n)) continue;
    for (std::size_t other : partition_.neighbours(n.arc)) {
      const bool forward = n.arc < other;
      for (const ArcLink& l :
           forward ? links(n.arc, other, ArcModel::Outer) : links(other, n.arc, ArcModel::Outer)) {
        const std::size_t mine = forward ? l.from_component : l.to_component;
        const std::size_t theirs = forward ? l.to_component : l.from_component;
        if (mine == n.component && escaping(ArcNode{other, theirs})) {
          add_with_neighbours(n.arc, out);
          add_with_neighbours(other, out);
        }
      }
    }
  }
  return out;
}

std::set<std::size_t> ArcGraph::arcs_to_split(const ArcSearch& outer) {
  std::set<std::size_t> out;
  const bool escapes = std::any_of(outer.nodes.begin(), outer.nodes.end(),
                                   [this](const ArcNode& n) { return escaping(n); });
  if (!escapes) return out;
  // The way, not only its end (docs/theory.md, "Order"): a plate that turns about a peg until
  // its reference point is beyond the threshold escapes at far orientations only.
  for (const ArcNode& n : outer.nodes) add_with_neighbours(n.arc, out);
  return out;
}

std::set<std::size_t> ArcGraph::escaping_arcs(const ArcSearch& outer) {
  std::set<std::size_t> out;
  for (const ArcNode& n : outer.nodes) {
    if (!slices_.summary(n.arc, ArcModel::Outer).escaping[n.component]) continue;
    if (n.arc != 0) {
      out.insert(n.arc);
    } else {
      for (std::size_t m : partition_.neighbours(0)) out.insert(m);
    }
  }
  return out;
}

}  // namespace cagecheck::detail
