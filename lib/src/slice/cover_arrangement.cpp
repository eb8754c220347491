// CGAL-heavy unit: segment arrangement with curve data, cover counts per layer, free cells,
// union-find components, point location.
#include "slice/cover_arrangement.hpp"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Surface_sweep_2.h>
#include <CGAL/Surface_sweep_2/Arr_construction_event.h>
#include <CGAL/Surface_sweep_2/Arr_construction_ss_visitor.h>
#include <CGAL/Surface_sweep_2/Arr_construction_subcurve.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace cagecheck::detail {
namespace {

constexpr int kLayers = 2;

// Side counts per layer, relative to the curve directed from its lexicographically smaller
// endpoint, so that overlapping pieces of different curves can simply be added when the sweep
// merges them.
struct Sides {
  std::array<int, kLayers> left{};
  std::array<int, kLayers> right{};
  friend bool operator==(const Sides&, const Sides&) = default;
};

struct MergeSides {
  Sides operator()(const Sides& a, const Sides& b) const {
    Sides s;
    for (int l = 0; l < kLayers; ++l) {
      s.left[l] = a.left[l] + b.left[l];
      s.right[l] = a.right[l] + b.right[l];
    }
    return s;
  }
};

using BaseTraits = CGAL::Arr_segment_traits_2<Kernel>;
using DataTraits = CGAL::Arr_curve_data_traits_2<BaseTraits, Sides, MergeSides>;

// The sweep asks for the intersections of every two curves that become neighbours on its line,
// the two sides of each corner of a polygon among them. For two segments that share an end and
// are not collinear, that end is all they share, and the sweep drops it (a shared left end is at
// or before its current event, a shared right end is their common right event:
// Surface_sweep_2::_intersect); CGAL would first construct the crossing of their lines and
// compare it with the event, which the interval filter cannot decide for equal points, so every
// such corner cost an exact (GMP) construction. Answering "nothing" for them changes no
// arrangement; collinear pairs (overlaps) still go to CGAL.
class Traits : public DataTraits {
 public:
  class Intersect_2 {
   public:
    explicit Intersect_2(const Traits& traits) : traits_(traits) {}
    template <typename OutputIterator>
    OutputIterator operator()(const X_monotone_curve_2& a, const X_monotone_curve_2& b,
                              OutputIterator out) const {
      if (share_an_end_only(a, b) || certainly_apart(a, b)) return out;
      return traits_.DataTraits::intersect_2_object()(a, b, out);
    }

   private:
    // Two segments that certainly do not meet: their boxes apart, or one's ends strictly on one
    // side of the other's line, in interval arithmetic on the points' own enclosures (each
    // holds the exact point, so a certain sign is the exact one). CGAL's own test gets there
    // too, but through a rounding-mode switch per predicate and box: most of a near-critical
    // slice's sweep time went to asking it for neighbours that never meet.
    static bool certainly_apart(const X_monotone_curve_2& a, const X_monotone_curve_2& b) {
      const auto& a0 = a.left().approx();
      const auto& a1 = a.right().approx();
      const auto& b0 = b.left().approx();
      const auto& b1 = b.right().approx();
      // x-monotone, left to right: x ranges are the ends' own.
      if (a1.x().sup() < b0.x().inf() || b1.x().sup() < a0.x().inf()) return true;
      const double a_low = std::min(a0.y().inf(), a1.y().inf());
      const double a_high = std::max(a0.y().sup(), a1.y().sup());
      const double b_low = std::min(b0.y().inf(), b1.y().inf());
      const double b_high = std::max(b0.y().sup(), b1.y().sup());
      if (a_high < b_low || b_high < a_low) return true;
      const CGAL::Protect_FPU_rounding<true> upward;
      return strictly_one_side(a0, a1, b0, b1) || strictly_one_side(b0, b1, a0, a1);
    }
    // Whether p and q lie strictly on the same side of the line through s and t (under an
    // upward rounding guard).
    template <class P>
    static bool strictly_one_side(const P& s, const P& t, const P& p, const P& q) {
      const auto dx = t.x() - s.x(), dy = t.y() - s.y();
      const auto side_p = dx * (p.y() - s.y()) - dy * (p.x() - s.x());
      const auto side_q = dx * (q.y() - s.y()) - dy * (q.x() - s.x());
      return (side_p.inf() > 0 && side_q.inf() > 0) || (side_p.sup() < 0 && side_q.sup() < 0);
    }
    static bool same(const KPoint& p, const KPoint& q) { return CGAL::identical(p, q) || p == q; }
    static bool share_an_end_only(const X_monotone_curve_2& a, const X_monotone_curve_2& b) {
      if (same(a.left(), b.left()))
        return CGAL::orientation(a.left(), a.right(), b.right()) != CGAL::COLLINEAR;
      if (same(a.right(), b.right()))
        return CGAL::orientation(a.left(), a.right(), b.left()) != CGAL::COLLINEAR;
      return false;
    }
    const Traits& traits_;
  };
  Intersect_2 intersect_2_object() const { return Intersect_2(*this); }
};
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;  // vertex, edge, face index
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using PointLocation = CGAL::Arr_walk_along_line_point_location<Arrangement>;
using FaceH = Arrangement::Face_const_handle;
using HalfedgeH = Arrangement::Halfedge_const_handle;
using VertexH = Arrangement::Vertex_const_handle;

class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t x) const {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  mutable std::vector<std::size_t> parent_;
};

// One layer's labels: cover count per face, free flag per edge, dense component ids.
struct Layer {
  std::vector<int> face_count;
  std::vector<char> edge_free;
  std::vector<char> vertex_on_free_edge;
  UnionFind cells;
  std::vector<long> component_of_root;  // dense id per union-find root, -1 if not free
  std::size_t component_count = 0;
};

}  // namespace

void append_piece_boundary(const ConvexPiece& piece, std::vector<BoundarySegment>& out) {
  for (std::size_t i = 0; i < piece.size(); ++i) {
    out.push_back(BoundarySegment{piece[i], piece[(i + 1) % piece.size()], 1, 0});
  }
}

std::vector<BoundarySegment> translated(const std::vector<BoundarySegment>& segments,
                                        const KVector& by) {
  std::vector<BoundarySegment> out;
  out.reserve(segments.size());
  for (const BoundarySegment& s : segments) {
    out.push_back(BoundarySegment{s.source + by, s.target + by, s.left, s.right});
  }
  return out;
}

struct CoverArrangement::Impl {
  Arrangement arrangement;
  std::vector<HalfedgeH> edge_handle;  // directed lexicographically
  std::vector<FaceH> face_handle;
  std::vector<VertexH> vertex_handle;
  std::array<Layer, kLayers> layers;
  int layer_count = 1;
  // While building: the deadline, and the cells a stop would have to free (Deadline::check).
  const Deadline* deadline = nullptr;
  double pending_cells = 0;
  void tick(std::size_t step) const {
    if (deadline && (step & 8191) == 0) deadline->check(pending_cells);
  }

  std::size_t face_node(FaceH f) const { return static_cast<std::size_t>(f->data()); }
  std::size_t edge_index(HalfedgeH h) const { return static_cast<std::size_t>(h->data()); }
  std::size_t edge_node(HalfedgeH h) const { return face_handle.size() + edge_index(h); }
  std::size_t vertex_node(VertexH v) const {
    return face_handle.size() + edge_handle.size() + static_cast<std::size_t>(v->data());
  }
  std::size_t node_count() const {
    return face_handle.size() + edge_handle.size() + vertex_handle.size();
  }

  // Faces on the left and right of the edge directed lexicographically.
  static FaceH lex_left(HalfedgeH h) {
    return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h->face() : h->twin()->face();
  }
  static FaceH lex_right(HalfedgeH h) {
    return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h->twin()->face() : h->face();
  }

  void index_cells() {
    int i = 0;
    for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f, ++i) {
      f->set_data(i);
      face_handle.push_back(f);
    }
    i = 0;
    for (auto e = arrangement.edges_begin(); e != arrangement.edges_end(); ++e, ++i) {
      Arrangement::Halfedge_handle h = e;
      if (h->direction() != CGAL::ARR_LEFT_TO_RIGHT) h = h->twin();
      h->set_data(i);
      h->twin()->set_data(i);
      edge_handle.push_back(h);
    }
    i = 0;
    for (auto v = arrangement.vertices_begin(); v != arrangement.vertices_end(); ++v, ++i) {
      v->set_data(i);
      vertex_handle.push_back(v);
    }
  }

  // Cover counts by a breadth-first walk from the unbounded face (count 0): crossing an edge
  // from its lexicographic left to its right removes the regions whose interior is on the left
  // and adds those on the right.
  void count_cover(int l) {
    std::vector<int>& count = layers[l].face_count;
    count.assign(face_handle.size(), -1);
    std::queue<FaceH> queue;
    const FaceH unbounded = arrangement.unbounded_face();
    count[face_node(unbounded)] = 0;
    queue.push(unbounded);
    auto visit_ccb = [&](HalfedgeH first, int c) {
      auto h = first;
      do {
        const Sides& s = h->curve().data();
        const bool on_left = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        const int neighbour = on_left ? c - (s.left[l] - s.right[l]) : c - (s.right[l] - s.left[l]);
        const auto g = h->twin()->face();
        int& slot = count[face_node(g)];
        if (slot < 0) {
          slot = neighbour;
          queue.push(g);
        } else if (slot != neighbour) {
          throw std::logic_error("cover arrangement: inconsistent cover counts");
        }
        h = h->next();
      } while (h != first);
    };
    std::size_t steps = 0;
    while (!queue.empty()) {
      tick(++steps);
      const auto f = queue.front();
      queue.pop();
      const int c = count[face_node(f)];
      for (auto it = f->outer_ccbs_begin(); it != f->outer_ccbs_end(); ++it) visit_ccb(*it, c);
      for (auto it = f->inner_ccbs_begin(); it != f->inner_ccbs_end(); ++it) visit_ccb(*it, c);
    }
    for (int c : count) {
      if (c < 0) throw std::logic_error("cover arrangement: a face was not reached");
    }
  }

  // An edge is free iff no region contains it in its interior: the regions covering its left
  // face are exactly those bounded by it on the left (docs/theory.md, "Configuration space and
  // slices", touching is free). A free face's boundary is free and a free edge's endpoints are
  // free, so the free cells of positive dimension are joined along these incidences.
  void label_and_connect(int l) {
    Layer& layer = layers[l];
    layer.edge_free.assign(edge_handle.size(), 0);
    layer.vertex_on_free_edge.assign(vertex_handle.size(), 0);
    layer.cells = UnionFind(node_count());
    for (std::size_t i = 0; i < edge_handle.size(); ++i) {
      tick(i + 1);
      const auto h = edge_handle[i];
      const Sides& s = h->curve().data();
      const int left = layer.face_count[face_node(lex_left(h))];
      const int right = layer.face_count[face_node(lex_right(h))];
      if (left < s.left[l] || right < s.right[l] || left - s.left[l] != right - s.right[l]) {
        throw std::logic_error("cover arrangement: edge labels disagree with face counts");
      }
      if (left != s.left[l]) continue;
      layer.edge_free[i] = 1;
      layer.vertex_on_free_edge[static_cast<std::size_t>(h->source()->data())] = 1;
      layer.vertex_on_free_edge[static_cast<std::size_t>(h->target()->data())] = 1;
      const std::size_t node = edge_node(h);
      layer.cells.join(node, vertex_node(h->source()));
      layer.cells.join(node, vertex_node(h->target()));
      if (left == 0) layer.cells.join(node, face_node(lex_left(h)));
      if (right == 0) layer.cells.join(node, face_node(lex_right(h)));
    }
    layer.component_of_root.assign(node_count(), -1);
    auto note = [&](std::size_t node) {
      const std::size_t r = layer.cells.find(node);
      if (layer.component_of_root[r] < 0)
        layer.component_of_root[r] = static_cast<long>(layer.component_count++);
    };
    // Number the unbounded component first so that its id is stable (0).
    note(face_node(arrangement.unbounded_face()));
    for (std::size_t f = 0; f < face_handle.size(); ++f) {
      if (layer.face_count[f] == 0) note(f);
    }
    for (std::size_t e = 0; e < edge_handle.size(); ++e) {
      if (layer.edge_free[e]) note(face_handle.size() + e);
    }
  }

  std::optional<std::size_t> component_of_node(int l, std::size_t node) const {
    const long id = layers[l].component_of_root[layers[l].cells.find(node)];
    if (id < 0) return std::nullopt;
    return static_cast<std::size_t>(id);
  }

  // The free cell (of positive dimension or a vertex on a free edge) holding p, in layer l.
  std::optional<std::size_t> node_at(int l, const KPoint& p) const {
    PointLocation locator(arrangement);
    const auto located = locator.locate(p);
    const Layer& layer = layers[l];
    if (const auto* f = boost::get<FaceH>(&located)) {
      if (layer.face_count[face_node(*f)] == 0) return face_node(*f);
    } else if (const auto* h = boost::get<HalfedgeH>(&located)) {
      if (layer.edge_free[edge_index(*h)]) return edge_node(*h);
    } else if (const auto* v = boost::get<VertexH>(&located)) {
      if (layer.vertex_on_free_edge[static_cast<std::size_t>((*v)->data())]) return vertex_node(*v);
    }
    return std::nullopt;
  }
};

CoverArrangement::CoverArrangement(const std::vector<BoundarySegment>& layer0,
                                   const Deadline& deadline)
    : impl_(std::make_unique<Impl>()) {
  build(layer0, {}, 1, deadline);
}

CoverArrangement::CoverArrangement(const std::vector<BoundarySegment>& layer0,
                                   const std::vector<BoundarySegment>& layer1,
                                   const Deadline& deadline)
    : impl_(std::make_unique<Impl>()) {
  build(layer0, layer1, 2, deadline);
}

namespace {

// CGAL::insert's sweep, made stoppable. The deadline is checked at every endpoint the sweep's
// initialisation sorts into its event queue and at every event of the sweep proper: the
// initialisation alone took 1.9 s for 400,000 segments, and an observer of the arrangement, the
// earlier way, saw nothing of it. The checks sit between two steps of the sweep, never inside an
// arrangement update (a throw from an observer's before_create_vertex leaked the vertex's point),
// and after a stop the sweep's own records are freed here: CGAL frees them only at the end of a
// completed sweep (a stop used to leak 230 MB on 400,000 segments).
using Allocator = Arrangement::Allocator;
using SweepEvent = CGAL::Arr_construction_event<Traits, Arrangement::Base, Allocator>;
using SweepCurve = CGAL::Arr_construction_subcurve<Traits, SweepEvent, Allocator>;
using SweepHelper = Arrangement::Topology_traits::Construction_helper<SweepEvent, SweepCurve>;

class StoppableVisitor : public CGAL::Arr_construction_ss_visitor<SweepHelper, StoppableVisitor> {
  using Base = CGAL::Arr_construction_ss_visitor<SweepHelper, StoppableVisitor>;

 public:
  StoppableVisitor(Arrangement::Base* arrangement, const Deadline& deadline, std::size_t curves)
      : Base(arrangement), deadline_(deadline), cells_(2.0 * static_cast<double>(curves)) {}

  using Base::update_event;
  // Called twice per curve by the initialisation, after the curve's record is made (its maximal
  // end first): the count of maximal ends is the count of records to free after a stop there.
  void update_event(Event* event, const Point_2& point, const X_monotone_curve_2& curve,
                    CGAL::Arr_curve_end end, bool is_new) {
    Base::update_event(event, point, curve, end, is_new);
    if (end == CGAL::ARR_MAX_END) ++initialised_;
    deadline_.check(cells_);
  }
  // Every event creates at most a vertex and the edges ending there; three cells per event
  // (a face per edge) is generous for what a stop must free.
  void before_handle_event(Event* event) {
    cells_ += 3;
    deadline_.check(cells_);
    Base::before_handle_event(event);
  }
  std::size_t initialised_curves() const { return initialised_; }

 private:
  const Deadline& deadline_;
  double cells_;
  std::size_t initialised_ = 0;
};

class StoppableSweep : public CGAL::Ss2::Surface_sweep_2<StoppableVisitor> {
  using Base = CGAL::Ss2::Surface_sweep_2<StoppableVisitor>;

 public:
  using Base::Base;
  template <class Iterator>
  void run(Iterator begin, Iterator end) {
    try {
      this->sweep(begin, end);
    } catch (const TimeLimitReached&) {
      release_after_stop(this->m_visitor->initialised_curves());
      throw;
    }
  }

 private:
  // What _complete_sweep frees, for the records made so far (the events free themselves with
  // the sweep's event container).
  void release_after_stop(std::size_t initialised) {
    const std::size_t made = std::min<std::size_t>(initialised, this->m_num_of_subCurves);
    for (std::size_t i = 0; i < made; ++i) {
      std::allocator_traits<Subcurve_alloc>::destroy(this->m_subCurveAlloc, this->m_subCurves + i);
    }
    if (this->m_num_of_subCurves > 0) {
      this->m_subCurveAlloc.deallocate(this->m_subCurves, this->m_num_of_subCurves);
    }
    this->m_num_of_subCurves = 0;
    for (Subcurve* overlap : this->m_overlap_subCurves) {
      std::allocator_traits<Subcurve_alloc>::destroy(this->m_subCurveAlloc, overlap);
      this->m_subCurveAlloc.deallocate(overlap, 1);
    }
    this->m_overlap_subCurves.clear();
  }
};

}  // namespace

void CoverArrangement::build(const std::vector<BoundarySegment>& layer0,
                             const std::vector<BoundarySegment>& layer1, int layers,
                             const Deadline& deadline) {
  impl_->layer_count = layers;
  std::vector<Traits::X_monotone_curve_2> curves;
  curves.reserve(layer0.size() + layer1.size());
  auto add = [&curves](const std::vector<BoundarySegment>& segments, int l) {
    for (const BoundarySegment& s : segments) {
      const CGAL::Comparison_result order = CGAL::compare_xy(s.source, s.target);
      if (order == CGAL::EQUAL) continue;
      Sides sides;
      sides.left[l] = order == CGAL::SMALLER ? s.left : s.right;
      sides.right[l] = order == CGAL::SMALLER ? s.right : s.left;
      curves.emplace_back(BaseTraits::X_monotone_curve_2(s.source, s.target), sides);
    }
  };
  add(layer0, 0);
  add(layer1, 1);
  deadline.check();
  {
    // As CGAL::insert into an empty arrangement (the segments are x-monotone already).
    StoppableVisitor visitor(&impl_->arrangement, deadline, curves.size());
    StoppableSweep sweep(impl_->arrangement.geometry_traits(), &visitor);
    sweep.run(curves.begin(), curves.end());
  }
  impl_->deadline = &deadline;
  impl_->pending_cells = 2.0 * static_cast<double>(curves.size()) +
                         static_cast<double>(impl_->arrangement.number_of_vertices() +
                                             impl_->arrangement.number_of_edges() +
                                             impl_->arrangement.number_of_faces());
  deadline.check(impl_->pending_cells);
  impl_->index_cells();
  for (int l = 0; l < impl_->layer_count; ++l) {
    deadline.check(impl_->pending_cells);
    impl_->count_cover(l);
    impl_->label_and_connect(l);
  }
  impl_->deadline = nullptr;  // the caller's deadline may not outlive the arrangement
}

CoverArrangement::~CoverArrangement() = default;
CoverArrangement::CoverArrangement(CoverArrangement&&) noexcept = default;
CoverArrangement& CoverArrangement::operator=(CoverArrangement&&) noexcept = default;

std::vector<BoundarySegment> CoverArrangement::union_boundary() const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  std::vector<BoundarySegment> out;
  for (std::size_t i = 0; i < m.edge_handle.size(); ++i) {
    if (!layer.edge_free[i]) continue;
    const auto h = m.edge_handle[i];
    const bool left_covered = layer.face_count[m.face_node(Impl::lex_left(h))] > 0;
    const bool right_covered = layer.face_count[m.face_node(Impl::lex_right(h))] > 0;
    if (!left_covered && !right_covered) continue;
    out.push_back(BoundarySegment{h->source()->point(), h->target()->point(), left_covered ? 1 : 0,
                                  right_covered ? 1 : 0});
  }
  return out;
}

std::size_t CoverArrangement::component_count() const {
  return impl_->layers[0].component_count;
}
std::size_t CoverArrangement::component_count_layer1() const {
  return impl_->layer_count > 1 ? impl_->layers[1].component_count : 0;
}

std::size_t CoverArrangement::unbounded_component() const {
  return *impl_->component_of_node(0, impl_->face_node(impl_->arrangement.unbounded_face()));
}

std::vector<ComponentSummary> CoverArrangement::components(const KPoint& centre, bool areas) const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  std::vector<ComponentSummary> out(layer.component_count);
  std::vector<char> seen_vertex(out.size(), 0);
  out[unbounded_component()].unbounded = true;
  for (std::size_t f = 0; areas && f < m.face_handle.size(); ++f) {
    if (layer.face_count[f] != 0) continue;
    const std::size_t c = *m.component_of_node(0, f);
    if (out[c].unbounded) continue;
    // Every boundary cycle is traversed with the face on its left: outer counter-clockwise,
    // holes clockwise, so the shoelace sum over all of them is the face's area.
    FT twice_area = 0;
    auto add_ccb = [&](HalfedgeH first) {
      auto h = first;
      do {
        const KPoint& p = h->source()->point();
        const KPoint& q = h->target()->point();
        twice_area += p.x() * q.y() - q.x() * p.y();
        h = h->next();
      } while (h != first);
    };
    const auto face = m.face_handle[f];
    for (auto it = face->outer_ccbs_begin(); it != face->outer_ccbs_end(); ++it) add_ccb(*it);
    for (auto it = face->inner_ccbs_begin(); it != face->inner_ccbs_end(); ++it) add_ccb(*it);
    out[c].area += twice_area / 2;
  }
  for (std::size_t v = 0; v < m.vertex_handle.size(); ++v) {
    if (!layer.vertex_on_free_edge[v]) continue;
    const std::size_t c = *m.component_of_node(0, m.vertex_node(m.vertex_handle[v]));
    if (out[c].unbounded) continue;
    const FT d = CGAL::squared_distance(m.vertex_handle[v]->point(), centre);
    if (!seen_vertex[c] || d > out[c].farthest_squared) out[c].farthest_squared = d;
    seen_vertex[c] = 1;
  }
  return out;
}

KPoint CoverArrangement::farthest_vertex(std::size_t component, const KPoint& centre) const {
  const Impl& m = *impl_;
  std::optional<KPoint> best;
  FT best_d = 0;
  for (std::size_t v = 0; v < m.vertex_handle.size(); ++v) {
    if (!m.layers[0].vertex_on_free_edge[v]) continue;
    if (*m.component_of_node(0, m.vertex_node(m.vertex_handle[v])) != component) continue;
    const FT d = CGAL::squared_distance(m.vertex_handle[v]->point(), centre);
    if (!best || d > best_d) {
      best = m.vertex_handle[v]->point();
      best_d = d;
    }
  }
  if (!best) throw std::logic_error("farthest_vertex: component without vertices");
  return *best;
}

std::optional<std::size_t> CoverArrangement::component_at(const KPoint& p) const {
  const auto node = impl_->node_at(0, p);
  if (!node) return std::nullopt;
  return impl_->component_of_node(0, *node);
}

bool CoverArrangement::in_covered_closure(const KPoint& p) const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  PointLocation locator(m.arrangement);
  const auto located = locator.locate(p);
  if (const auto* f = boost::get<FaceH>(&located)) return layer.face_count[m.face_node(*f)] > 0;
  if (const auto* h = boost::get<HalfedgeH>(&located)) {
    return !layer.edge_free[m.edge_index(*h)] || layer.face_count[m.face_node((*h)->face())] > 0 ||
           layer.face_count[m.face_node((*h)->twin()->face())] > 0;
  }
  if (const auto* v = boost::get<VertexH>(&located)) {
    if ((*v)->is_isolated()) return layer.face_count[m.face_node((*v)->face())] > 0;
    auto h = (*v)->incident_halfedges();
    const auto first = h;
    do {
      if (layer.face_count[m.face_node(h->face())] > 0) return true;
      ++h;
    } while (h != first);
  }
  return false;
}

std::vector<SharedPoint> CoverArrangement::shared_points() const {
  const Impl& m = *impl_;
  if (m.layer_count < 2) throw std::logic_error("shared_points needs two layers");
  std::vector<SharedPoint> out;
  std::map<std::pair<std::size_t, std::size_t>, bool> seen;
  // A vertex on a free edge of each layer is free in both; every nonempty intersection of two
  // bounded closed components contains such a vertex (a vertex of the overlay of their
  // boundaries), so one per pair of components suffices.
  for (std::size_t v = 0; v < m.vertex_handle.size(); ++v) {
    if (!m.layers[0].vertex_on_free_edge[v] || !m.layers[1].vertex_on_free_edge[v]) continue;
    const std::size_t node = m.vertex_node(m.vertex_handle[v]);
    const std::size_t c0 = *m.component_of_node(0, node);
    const std::size_t c1 = *m.component_of_node(1, node);
    if (seen.emplace(std::make_pair(c0, c1), true).second) {
      out.push_back(SharedPoint{c0, c1, m.vertex_handle[v]->point()});
    }
  }
  // The unbounded components always meet beyond the last vertex.
  const std::size_t u = m.face_node(m.arrangement.unbounded_face());
  const std::size_t u0 = *m.component_of_node(0, u);
  const std::size_t u1 = *m.component_of_node(1, u);
  if (!seen.count({u0, u1})) {
    FT x = 0;
    FT y = 0;
    bool any = false;
    for (const auto& v : m.vertex_handle) {
      if (!any || v->point().x() > x) {
        x = v->point().x();
        y = v->point().y();
      }
      any = true;
    }
    out.push_back(SharedPoint{u0, u1, KPoint(x + 1, y)});
  }
  return out;
}

LinkPoints CoverArrangement::link_points() const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  LinkPoints out;
  // No segment: the whole plane is one free component.
  if (m.vertex_handle.empty()) {
    out.components.push_back(KPoint(0, 0));
    return out;
  }
  // Every component has a free edge (a free face is bounded by free edges; the unbounded face
  // by some, once there is a segment), so a vertex on one stands for it.
  std::vector<char> seen(layer.component_count, 0);
  for (std::size_t v = 0; v < m.vertex_handle.size(); ++v) {
    const VertexH vertex = m.vertex_handle[v];
    if (layer.vertex_on_free_edge[v]) {
      const std::size_t c = *m.component_of_node(0, m.vertex_node(vertex));
      if (!seen[c]) out.components.push_back(vertex->point());
      seen[c] = 1;
      continue;
    }
    if (vertex->is_isolated()) continue;  // segments have positive length: never
    // Each region whose boundary passes through the vertex labels at least two of its edges.
    int through_twice = 0;
    int most = 0;
    auto h = vertex->incident_halfedges();
    const auto first = h;
    do {
      const Sides& s = h->curve().data();
      through_twice += s.left[0] + s.right[0];
      most = std::max(most, layer.face_count[m.face_node(h->face())]);
      ++h;
    } while (h != first);
    if (2 * most <= through_twice) out.isolated.push_back(vertex->point());
  }
  return out;
}

std::vector<ArrangementEdge> CoverArrangement::edges_of_layer0() const {
  std::vector<ArrangementEdge> out;
  out.reserve(impl_->edge_handle.size());
  for (std::size_t i = 0; i < impl_->edge_handle.size(); ++i) {
    const auto h = impl_->edge_handle[i];
    out.push_back(ArrangementEdge{h->source()->point(), h->target()->point(),
                                  impl_->layers[0].edge_free[i] != 0});
  }
  return out;
}

std::vector<KPoint> CoverArrangement::vertex_points() const {
  std::vector<KPoint> out;
  out.reserve(impl_->vertex_handle.size());
  for (const auto& v : impl_->vertex_handle) out.push_back(v->point());
  return out;
}

std::vector<ArrangementFace> CoverArrangement::faces_of_layer0() const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  std::vector<ArrangementFace> out;
  out.reserve(m.face_handle.size());
  auto cycle = [](HalfedgeH first) {
    std::vector<KPoint> points;
    auto h = first;
    do {
      points.push_back(h->source()->point());
      h = h->next();
    } while (h != first);
    return points;
  };
  for (std::size_t f = 0; f < m.face_handle.size(); ++f) {
    const auto face = m.face_handle[f];
    ArrangementFace drawn;
    drawn.covered = layer.face_count[f] > 0;
    drawn.unbounded = face->is_unbounded();
    if (!drawn.covered) drawn.component = m.component_of_node(0, f);
    for (auto it = face->outer_ccbs_begin(); it != face->outer_ccbs_end(); ++it)
      drawn.cycles.push_back(cycle(*it));
    for (auto it = face->inner_ccbs_begin(); it != face->inner_ccbs_end(); ++it)
      drawn.cycles.push_back(cycle(*it));
    out.push_back(std::move(drawn));
  }
  return out;
}

std::vector<FreeSlit> CoverArrangement::free_slits_of_layer0() const {
  const Impl& m = *impl_;
  const Layer& layer = m.layers[0];
  std::vector<FreeSlit> out;
  for (std::size_t i = 0; i < m.edge_handle.size(); ++i) {
    if (!layer.edge_free[i]) continue;
    const auto h = m.edge_handle[i];
    if (layer.face_count[m.face_node(h->face())] == 0 ||
        layer.face_count[m.face_node(h->twin()->face())] == 0)
      continue;
    out.push_back(FreeSlit{h->source()->point(), h->target()->point(),
                           *m.component_of_node(0, m.edge_node(h))});
  }
  return out;
}

std::size_t CoverArrangement::vertices() const {
  return impl_->arrangement.number_of_vertices();
}
std::size_t CoverArrangement::edges() const {
  return impl_->arrangement.number_of_edges();
}
std::size_t CoverArrangement::faces() const {
  return impl_->arrangement.number_of_faces();
}

}  // namespace cagecheck::detail
