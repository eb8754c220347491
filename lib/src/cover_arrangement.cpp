// CGAL-heavy unit: segment arrangement with curve data, cover counts, free cells, union-find.
#include "cover_arrangement.hpp"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_walk_along_line_point_location.h>
#include <CGAL/Arrangement_2.h>

#include <numeric>
#include <queue>
#include <stdexcept>

namespace cagecheck::detail {
namespace {

// Side counts relative to the curve directed from its lexicographically smaller endpoint, so
// that overlapping pieces of different curves can simply be added when the sweep merges them.
struct Sides {
  int left = 0;
  int right = 0;
  friend bool operator==(const Sides&, const Sides&) = default;
};

struct MergeSides {
  Sides operator()(const Sides& a, const Sides& b) const { return {a.left + b.left, a.right + b.right}; }
};

using BaseTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_curve_data_traits_2<BaseTraits, Sides, MergeSides>;
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;  // vertex, halfedge, face index
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using PointLocation = CGAL::Arr_walk_along_line_point_location<Arrangement>;

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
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
  std::vector<int> face_count;      // regions containing each face
  std::vector<char> edge_free;      // per edge index
  std::vector<Arrangement::Halfedge_const_handle> edge_handle;  // lexicographic direction
  std::vector<Arrangement::Face_const_handle> face_handle;
  std::vector<Arrangement::Vertex_const_handle> vertex_handle;
  std::size_t free_component_count = 0;
  mutable UnionFind cells{0};  // faces, then edges, then vertices

  std::size_t face_node(Arrangement::Face_const_handle f) const { return static_cast<std::size_t>(f->data()); }
  std::size_t edge_node(Arrangement::Halfedge_const_handle h) const { return face_handle.size() + static_cast<std::size_t>(h->data()); }
  std::size_t vertex_node(Arrangement::Vertex_const_handle v) const {
    return face_handle.size() + edge_handle.size() + static_cast<std::size_t>(v->data());
  }

  // Faces on the left and right of the edge directed lexicographically.
  static Arrangement::Face_const_handle lex_left(Arrangement::Halfedge_const_handle h) {
    return h->direction() == CGAL::ARR_LEFT_TO_RIGHT ? h->face() : h->twin()->face();
  }
  static Arrangement::Face_const_handle lex_right(Arrangement::Halfedge_const_handle h) {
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
  void count_cover() {
    face_count.assign(face_handle.size(), -1);
    std::queue<Arrangement::Face_const_handle> queue;
    const Arrangement::Face_const_handle unbounded = arrangement.unbounded_face();
    face_count[face_node(unbounded)] = 0;
    queue.push(unbounded);
    auto visit_ccb = [&](Arrangement::Halfedge_const_handle first, int count) {
      auto h = first;
      do {
        const Sides& s = h->curve().data();
        const bool on_left = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        // count(h->face()) - count(twin face) = left - right if h->face() is the lex-left face.
        const int neighbour = on_left ? count - (s.left - s.right) : count - (s.right - s.left);
        const auto g = h->twin()->face();
        int& slot = face_count[face_node(g)];
        if (slot < 0) {
          slot = neighbour;
          queue.push(g);
        } else if (slot != neighbour) {
          throw std::logic_error("cover arrangement: inconsistent cover counts");
        }
        h = h->next();
      } while (h != first);
    };
    while (!queue.empty()) {
      const auto f = queue.front();
      queue.pop();
      const int count = face_count[face_node(f)];
      for (auto c = f->outer_ccbs_begin(); c != f->outer_ccbs_end(); ++c) visit_ccb(*c, count);
      for (auto c = f->inner_ccbs_begin(); c != f->inner_ccbs_end(); ++c) visit_ccb(*c, count);
    }
    for (int c : face_count) {
      if (c < 0) throw std::logic_error("cover arrangement: a face was not reached");
    }
  }

  // An edge is free iff no region contains it in its interior: the regions covering its left
  // face are exactly those bounded by it on the left (DESIGN.md section 3, touching is free).
  void label_edges_and_connect() {
    edge_free.assign(edge_handle.size(), 0);
    cells = UnionFind(face_handle.size() + edge_handle.size() + vertex_handle.size());
    for (std::size_t i = 0; i < edge_handle.size(); ++i) {
      const auto h = edge_handle[i];
      const Sides& s = h->curve().data();
      const int left = face_count[face_node(lex_left(h))];
      const int right = face_count[face_node(lex_right(h))];
      if (left < s.left || right < s.right || left - s.left != right - s.right) {
        throw std::logic_error("cover arrangement: edge labels disagree with face counts");
      }
      if (left != s.left) continue;
      edge_free[i] = 1;
      const std::size_t node = edge_node(h);
      cells.join(node, vertex_node(h->source()));
      cells.join(node, vertex_node(h->target()));
      if (left == 0) cells.join(node, face_node(lex_left(h)));
      if (right == 0) cells.join(node, face_node(lex_right(h)));
    }
    std::vector<char> root_seen(face_handle.size() + edge_handle.size() + vertex_handle.size(), 0);
    auto note = [&](std::size_t node) {
      const std::size_t r = cells.find(node);
      if (!root_seen[r]) {
        root_seen[r] = 1;
        ++free_component_count;
      }
    };
    for (std::size_t f = 0; f < face_handle.size(); ++f) {
      if (face_count[f] == 0) note(f);
    }
    for (std::size_t e = 0; e < edge_handle.size(); ++e) {
      if (edge_free[e]) note(face_handle.size() + e);
    }
  }
};

CoverArrangement::CoverArrangement(const std::vector<BoundarySegment>& segments)
    : impl_(std::make_unique<Impl>()) {
  std::vector<Traits::Curve_2> curves;
  curves.reserve(segments.size());
  for (const BoundarySegment& s : segments) {
    const CGAL::Comparison_result order = CGAL::compare_xy(s.source, s.target);
    if (order == CGAL::EQUAL) continue;
    const Sides sides = order == CGAL::SMALLER ? Sides{s.left, s.right} : Sides{s.right, s.left};
    curves.emplace_back(BaseTraits::Curve_2(s.source, s.target), sides);
  }
  CGAL::insert(impl_->arrangement, curves.begin(), curves.end());
  impl_->index_cells();
  impl_->count_cover();
  impl_->label_edges_and_connect();
}

CoverArrangement::~CoverArrangement() = default;
CoverArrangement::CoverArrangement(CoverArrangement&&) noexcept = default;
CoverArrangement& CoverArrangement::operator=(CoverArrangement&&) noexcept = default;

std::vector<BoundarySegment> CoverArrangement::union_boundary() const {
  std::vector<BoundarySegment> out;
  for (std::size_t i = 0; i < impl_->edge_handle.size(); ++i) {
    if (!impl_->edge_free[i]) continue;
    const auto h = impl_->edge_handle[i];
    const bool left_covered = impl_->face_count[impl_->face_node(Impl::lex_left(h))] > 0;
    const bool right_covered = impl_->face_count[impl_->face_node(Impl::lex_right(h))] > 0;
    if (!left_covered && !right_covered) continue;
    out.push_back(BoundarySegment{h->source()->point(), h->target()->point(), left_covered ? 1 : 0,
                                  right_covered ? 1 : 0});
  }
  return out;
}

FreeComponent CoverArrangement::component_of(const KPoint& start, bool start_free_exactly,
                                             const std::optional<FT>& threshold_squared) const {
  const Impl& m = *impl_;
  FreeComponent out;
  PointLocation locator(m.arrangement);
  const auto located = locator.locate(start);
  std::optional<std::size_t> node;
  if (const auto* f = boost::get<Arrangement::Face_const_handle>(&located)) {
    if (m.face_count[m.face_node(*f)] == 0) node = m.face_node(*f);
  } else if (const auto* h = boost::get<Arrangement::Halfedge_const_handle>(&located)) {
    const std::size_t e = static_cast<std::size_t>((*h)->data());
    if (m.edge_free[e]) node = m.edge_node(*h);
  } else if (const auto* v = boost::get<Arrangement::Vertex_const_handle>(&located)) {
    // A vertex is in a free component iff some incident edge is free (a free face's boundary is
    // free); otherwise it is free only as an isolated point, which the exact test decides.
    auto h = (*v)->incident_halfedges();
    const auto first = h;
    if (!(*v)->is_isolated()) {
      do {
        if (m.edge_free[static_cast<std::size_t>(h->data())]) node = m.vertex_node(*v);
        ++h;
      } while (h != first && !node);
    }
  }
  if (!node) {
    // The start is covered here, or free only as a point all of whose surroundings are covered
    // (a pinch that the union boundary does not keep): in both cases no motion is possible.
    if (start_free_exactly) {
      out.start_free = true;
      out.bounded = true;
      out.isolated_point = true;
      out.area = Rational(0);
      out.farthest_squared = Rational(0);
    }
    return out;
  }
  out.start_free = true;
  const std::size_t root = m.cells.find(*node);
  if (m.cells.find(m.face_node(m.arrangement.unbounded_face())) == root) {
    out.bounded = false;
    out.reaches_threshold = true;
    return out;
  }
  out.bounded = true;
  FT area = 0;
  for (std::size_t f = 0; f < m.face_handle.size(); ++f) {
    if (m.face_count[f] != 0 || m.cells.find(f) != root) continue;
    // Every boundary cycle is traversed with the face on its left: outer counter-clockwise,
    // holes clockwise, so the shoelace sum over all of them is the face's area.
    auto add_ccb = [&](Arrangement::Halfedge_const_handle first) {
      auto h = first;
      do {
        const KPoint& p = h->source()->point();
        const KPoint& q = h->target()->point();
        area += p.x() * q.y() - q.x() * p.y();
        h = h->next();
      } while (h != first);
    };
    const auto face = m.face_handle[f];
    for (auto c = face->outer_ccbs_begin(); c != face->outer_ccbs_end(); ++c) add_ccb(*c);
    for (auto c = face->inner_ccbs_begin(); c != face->inner_ccbs_end(); ++c) add_ccb(*c);
  }
  FT farthest = 0;
  bool any_vertex = false;
  for (std::size_t v = 0; v < m.vertex_handle.size(); ++v) {
    if (m.cells.find(m.face_handle.size() + m.edge_handle.size() + v) != root) continue;
    const FT d = CGAL::squared_distance(m.vertex_handle[v]->point(), start);
    if (!any_vertex || d > farthest) farthest = d;
    any_vertex = true;
  }
  out.area = to_rational(area / 2);
  out.farthest_squared = to_rational(farthest);
  out.reaches_threshold = threshold_squared && farthest > *threshold_squared;
  return out;
}

std::size_t CoverArrangement::vertices() const { return impl_->arrangement.number_of_vertices(); }
std::size_t CoverArrangement::edges() const { return impl_->arrangement.number_of_edges(); }
std::size_t CoverArrangement::faces() const { return impl_->arrangement.number_of_faces(); }
std::size_t CoverArrangement::free_components() const { return impl_->free_component_count; }

}  // namespace cagecheck::detail
