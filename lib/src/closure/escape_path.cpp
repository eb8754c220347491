// CGAL-heavy unit: constrained Delaunay triangulation of a slice arrangement and a breadth-first
// search over its free cells.
#include "closure/escape_path.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>

#include <map>
#include <queue>
#include <tuple>

namespace cagecheck::detail {
namespace {

using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Default, CGAL::Exact_predicates_tag>;
using VertexH = CDT::Vertex_handle;
using FaceH = CDT::Face_handle;

// A cell of the triangulation: a vertex (kind 0), an edge (kind 1, by its two end vertices) or
// a triangle (kind 2).
struct Cell {
  int kind = 0;
  VertexH a, b;
  FaceH face;
};

using CellKey = std::tuple<int, const void*, const void*>;

CellKey key_of(const Cell& c) {
  if (c.kind == 0) return {0, &*c.a, nullptr};
  if (c.kind == 1) {
    const void* x = &*c.a;
    const void* y = &*c.b;
    return {1, std::min(x, y), std::max(x, y)};
  }
  return {2, &*c.face, nullptr};
}

KPoint representative(const Cell& c) {
  if (c.kind == 0) return c.a->point();
  if (c.kind == 1) return CGAL::midpoint(c.a->point(), c.b->point());
  return CGAL::centroid(c.face->vertex(0)->point(), c.face->vertex(1)->point(), c.face->vertex(2)->point());
}

}  // namespace

std::optional<std::vector<KPoint>> path_in_component(const CoverArrangement& arrangement,
                                                     std::size_t component, const KPoint& from,
                                                     const KPoint& to, const KPoint& centre,
                                                     const FT& half_size, const Deadline& deadline) {
  CDT cdt;
  std::size_t step = 0;
  for (const ArrangementEdge& e : arrangement.edges_of_layer0()) {
    if ((++step & 1023) == 0) deadline.check();
    cdt.insert_constraint(e.source, e.target);
  }
  const FT x0 = centre.x() - half_size, x1 = centre.x() + half_size;
  const FT y0 = centre.y() - half_size, y1 = centre.y() + half_size;
  for (const KPoint& corner : {KPoint(x0, y0), KPoint(x1, y0), KPoint(x1, y1), KPoint(x0, y1)}) cdt.insert(corner);
  const VertexH start = cdt.insert(from);
  const VertexH goal = cdt.insert(to);

  // Triangles joined across unconstrained edges lie in one face of the arrangement (every
  // arrangement edge is a constraint, and triangulation edges cross no constraint), so one point
  // location per such region answers for all its triangles and for the unconstrained edges
  // between them; only constrained edges and vertices are located one by one.
  std::map<const void*, int> region_of;  // finite face -> region
  std::vector<FaceH> region_face;        // a face of each region
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (region_of.count(&*f)) continue;
    const int r = static_cast<int>(region_face.size());
    region_face.push_back(f);
    std::vector<FaceH> stack{f};
    region_of.emplace(&*f, r);
    while (!stack.empty()) {
      const FaceH g = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const FaceH h = g->neighbor(i);
        if (cdt.is_infinite(h) || cdt.is_constrained(std::make_pair(g, i)) || region_of.count(&*h)) continue;
        region_of.emplace(&*h, r);
        stack.push_back(h);
      }
    }
  }
  std::vector<signed char> region_free(region_face.size(), -1);
  auto in_component = [&](const KPoint& p) {
    const auto at = arrangement.component_at(p);
    return at && *at == component;
  };
  auto face_free = [&](const FaceH& f) {
    const int r = region_of.at(&*f);
    if (region_free[static_cast<std::size_t>(r)] < 0) {
      region_free[static_cast<std::size_t>(r)] = in_component(representative(Cell{2, {}, {}, region_face[static_cast<std::size_t>(r)]}));
    }
    return region_free[static_cast<std::size_t>(r)] == 1;
  };
  auto cell_free = [&](const Cell& c) {
    if (c.kind == 2) return face_free(c.face);
    if (c.kind == 1) {
      FaceH g;
      int i = 0;
      if (cdt.is_edge(c.a, c.b, g, i) && !cdt.is_constrained(std::make_pair(g, i))) {
        const FaceH side = cdt.is_infinite(g) ? g->neighbor(i) : g;
        if (!cdt.is_infinite(side)) return face_free(side);
      }
    }
    return in_component(representative(c));
  };

  std::map<CellKey, int> id;
  std::vector<Cell> cells;
  std::vector<int> parent;
  std::vector<char> is_free;
  auto add = [&](const Cell& c, int from_id) -> int {
    const CellKey k = key_of(c);
    if (auto it = id.find(k); it != id.end()) return -1;
    const int n = static_cast<int>(cells.size());
    id.emplace(k, n);
    cells.push_back(c);
    parent.push_back(from_id);
    is_free.push_back(cell_free(c));
    return n;
  };

  std::queue<int> queue;
  if (add(Cell{0, start, {}, {}}, -1) < 0 || !is_free[0]) return std::nullopt;
  queue.push(0);
  int found = -1;
  while (!queue.empty() && found < 0) {
    if ((++step & 1023) == 0) deadline.check();
    const int n = queue.front();
    queue.pop();
    const Cell c = cells[static_cast<std::size_t>(n)];
    std::vector<Cell> next;
    if (c.kind == 0) {
      if (c.a == goal) {
        found = n;
        break;
      }
      auto f = cdt.incident_faces(c.a), done = f;
      do {
        if (!cdt.is_infinite(f)) next.push_back(Cell{2, {}, {}, f});
      } while (++f != done);
      auto e = cdt.incident_edges(c.a), edone = e;
      do {
        if (!cdt.is_infinite(*e)) {
          const FaceH g = e->first;
          next.push_back(Cell{1, g->vertex(CDT::cw(e->second)), g->vertex(CDT::ccw(e->second)), {}});
        }
      } while (++e != edone);
    } else if (c.kind == 1) {
      next.push_back(Cell{0, c.a, {}, {}});
      next.push_back(Cell{0, c.b, {}, {}});
      FaceH g;
      int i = 0;
      if (cdt.is_edge(c.a, c.b, g, i)) {
        if (!cdt.is_infinite(g)) next.push_back(Cell{2, {}, {}, g});
        const FaceH h = g->neighbor(i);
        if (!cdt.is_infinite(h)) next.push_back(Cell{2, {}, {}, h});
      }
    } else {
      for (int i = 0; i < 3; ++i) {
        next.push_back(Cell{0, c.face->vertex(i), {}, {}});
        next.push_back(Cell{1, c.face->vertex(CDT::cw(i)), c.face->vertex(CDT::ccw(i)), {}});
      }
    }
    for (const Cell& d : next) {
      const int m = add(d, n);
      if (m >= 0 && is_free[static_cast<std::size_t>(m)]) queue.push(m);
    }
  }
  if (found < 0) return std::nullopt;
  std::vector<KPoint> reversed;
  for (int n = found; n >= 0; n = parent[static_cast<std::size_t>(n)]) {
    reversed.push_back(representative(cells[static_cast<std::size_t>(n)]));
  }
  // The first and last representatives are the vertices at `from` and `to` themselves.
  return std::vector<KPoint>(reversed.rbegin(), reversed.rend());
}

}  // namespace cagecheck::detail
