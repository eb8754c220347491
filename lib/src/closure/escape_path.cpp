// CGAL-heavy unit: constrained Delaunay triangulation of a slice arrangement and a breadth-first
// search over its free cells.
#include "closure/escape_path.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>

#include <map>
#include <queue>
#include <tuple>

namespace cagecheck::detail {
namespace {

using CDT =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Default, CGAL::Exact_predicates_tag>;
using VertexH = CDT::Vertex_handle;
using FaceH = CDT::Face_handle;

// A cell of the triangulation: a vertex, an edge (by its two end vertices) or a triangle.
enum class CellKind { Vertex, Edge, Triangle };

struct Cell {
  CellKind kind = CellKind::Vertex;
  VertexH a, b;
  FaceH face;
};

Cell vertex_cell(VertexH v) {
  return Cell{CellKind::Vertex, v, {}, {}};
}
Cell edge_cell(VertexH a, VertexH b) {
  return Cell{CellKind::Edge, a, b, {}};
}
Cell triangle_cell(FaceH f) {
  return Cell{CellKind::Triangle, {}, {}, f};
}

using CellKey = std::tuple<CellKind, const void*, const void*>;

CellKey key_of(const Cell& c) {
  switch (c.kind) {
    case CellKind::Vertex:
      return {c.kind, &*c.a, nullptr};
    case CellKind::Edge: {
      const void* x = &*c.a;
      const void* y = &*c.b;
      return {c.kind, std::min(x, y), std::max(x, y)};
    }
    case CellKind::Triangle:
      break;
  }
  return {c.kind, &*c.face, nullptr};
}

KPoint representative(const Cell& c) {
  if (c.kind == CellKind::Vertex) return c.a->point();
  if (c.kind == CellKind::Edge) return CGAL::midpoint(c.a->point(), c.b->point());
  return CGAL::centroid(c.face->vertex(0)->point(), c.face->vertex(1)->point(),
                        c.face->vertex(2)->point());
}

// The constrained triangulation of one slice's arrangement inside a box, with which of its cells
// lie in the component (free), and the breadth-first search over free cells.
class CellSearch {
 public:
  CellSearch(const CoverArrangement& arrangement, std::size_t component, const Deadline& deadline)
      : arrangement_(arrangement), component_(component), deadline_(deadline) {}

  // Every arrangement edge a constraint, the box's corners, and the two ends of the path.
  void triangulate(const KPoint& from, const KPoint& to, const KPoint& centre,
                   const FT& half_size) {
    for (const ArrangementEdge& e : arrangement_.edges_of_layer0()) {
      tick();
      cdt_.insert_constraint(e.source, e.target);
    }
    const FT x0 = centre.x() - half_size, x1 = centre.x() + half_size;
    const FT y0 = centre.y() - half_size, y1 = centre.y() + half_size;
    for (const KPoint& corner : {KPoint(x0, y0), KPoint(x1, y0), KPoint(x1, y1), KPoint(x0, y1)})
      cdt_.insert(corner);
    start_ = cdt_.insert(from);
    goal_ = cdt_.insert(to);
    label_regions();
  }

  std::optional<std::vector<KPoint>> path() {
    std::queue<int> queue;
    if (add(vertex_cell(start_), -1) < 0 || !is_free_[0]) return std::nullopt;
    queue.push(0);
    int found = -1;
    while (!queue.empty() && found < 0) {
      tick();
      const int n = queue.front();
      queue.pop();
      const Cell c = cells_[static_cast<std::size_t>(n)];
      if (c.kind == CellKind::Vertex && c.a == goal_) {
        found = n;
        break;
      }
      for (const Cell& d : neighbours(c)) {
        const int m = add(d, n);
        if (m >= 0 && is_free_[static_cast<std::size_t>(m)]) queue.push(m);
      }
    }
    if (found < 0) return std::nullopt;
    std::vector<KPoint> reversed;
    for (int n = found; n >= 0; n = parent_[static_cast<std::size_t>(n)]) {
      reversed.push_back(representative(cells_[static_cast<std::size_t>(n)]));
    }
    // The first and last representatives are the vertices at `from` and `to` themselves.
    return std::vector<KPoint>(reversed.rbegin(), reversed.rend());
  }

 private:
  void tick() {
    if ((++step_ & 1023) == 0) deadline_.check();
  }

  // Triangles joined across unconstrained edges lie in one face of the arrangement (every
  // arrangement edge is a constraint, and triangulation edges cross no constraint), so one point
  // location per such region answers for all its triangles and for the unconstrained edges
  // between them; only constrained edges and vertices are located one by one.
  void label_regions() {
    for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
      if (region_of_.count(&*f)) continue;
      const int r = static_cast<int>(region_face_.size());
      region_face_.push_back(f);
      std::vector<FaceH> stack{f};
      region_of_.emplace(&*f, r);
      while (!stack.empty()) {
        const FaceH g = stack.back();
        stack.pop_back();
        for (int i = 0; i < 3; ++i) {
          const FaceH h = g->neighbor(i);
          if (cdt_.is_infinite(h) || cdt_.is_constrained(std::make_pair(g, i)) ||
              region_of_.count(&*h))
            continue;
          region_of_.emplace(&*h, r);
          stack.push_back(h);
        }
      }
    }
    region_free_.assign(region_face_.size(), -1);
  }

  bool in_component(const KPoint& p) const {
    const auto at = arrangement_.component_at(p);
    return at && *at == component_;
  }

  bool face_free(const FaceH& f) {
    const std::size_t r = static_cast<std::size_t>(region_of_.at(&*f));
    if (region_free_[r] < 0)
      region_free_[r] = in_component(representative(triangle_cell(region_face_[r])));
    return region_free_[r] == 1;
  }

  bool cell_free(const Cell& c) {
    if (c.kind == CellKind::Triangle) return face_free(c.face);
    if (c.kind == CellKind::Edge) {
      FaceH g;
      int i = 0;
      if (cdt_.is_edge(c.a, c.b, g, i) && !cdt_.is_constrained(std::make_pair(g, i))) {
        const FaceH side = cdt_.is_infinite(g) ? g->neighbor(i) : g;
        if (!cdt_.is_infinite(side)) return face_free(side);
      }
    }
    return in_component(representative(c));
  }

  // The cell's id, or -1 when it was seen before.
  int add(const Cell& c, int from_id) {
    const CellKey k = key_of(c);
    if (id_.count(k)) return -1;
    const int n = static_cast<int>(cells_.size());
    id_.emplace(k, n);
    cells_.push_back(c);
    parent_.push_back(from_id);
    is_free_.push_back(cell_free(c));
    return n;
  }

  // The cells a straight step from `c` can enter: those whose closure meets it.
  std::vector<Cell> neighbours(const Cell& c) const {
    std::vector<Cell> next;
    if (c.kind == CellKind::Vertex) {
      auto f = cdt_.incident_faces(c.a), done = f;
      do {
        if (!cdt_.is_infinite(f)) next.push_back(triangle_cell(f));
      } while (++f != done);
      auto e = cdt_.incident_edges(c.a), edone = e;
      do {
        if (!cdt_.is_infinite(*e)) {
          const FaceH g = e->first;
          next.push_back(edge_cell(g->vertex(CDT::cw(e->second)), g->vertex(CDT::ccw(e->second))));
        }
      } while (++e != edone);
    } else if (c.kind == CellKind::Edge) {
      next.push_back(vertex_cell(c.a));
      next.push_back(vertex_cell(c.b));
      FaceH g;
      int i = 0;
      if (cdt_.is_edge(c.a, c.b, g, i)) {
        if (!cdt_.is_infinite(g)) next.push_back(triangle_cell(g));
        const FaceH h = g->neighbor(i);
        if (!cdt_.is_infinite(h)) next.push_back(triangle_cell(h));
      }
    } else {
      for (int i = 0; i < 3; ++i) {
        next.push_back(vertex_cell(c.face->vertex(i)));
        next.push_back(edge_cell(c.face->vertex(CDT::cw(i)), c.face->vertex(CDT::ccw(i))));
      }
    }
    return next;
  }

  const CoverArrangement& arrangement_;
  std::size_t component_;
  const Deadline& deadline_;
  std::size_t step_ = 0;
  CDT cdt_;
  VertexH start_, goal_;
  std::map<const void*, int> region_of_;  // finite face -> region
  std::vector<FaceH> region_face_;        // a face of each region
  std::vector<signed char> region_free_;  // -1 not yet located
  std::map<CellKey, int> id_;
  std::vector<Cell> cells_;
  std::vector<int> parent_;
  std::vector<char> is_free_;
};

}  // namespace

std::optional<std::vector<KPoint>> path_in_component(const CoverArrangement& arrangement,
                                                     std::size_t component, const KPoint& from,
                                                     const KPoint& to, const KPoint& centre,
                                                     const FT& half_size,
                                                     const Deadline& deadline) {
  CellSearch search(arrangement, component, deadline);
  search.triangulate(from, to, centre, half_size);
  return search.path();
}

}  // namespace cagecheck::detail
