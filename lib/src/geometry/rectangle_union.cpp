#include "geometry/rectangle_union.hpp"

#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace cagecheck::detail {
namespace {

// A side on one line: from `a` to `b` along the line's coordinate (a < b: the side runs in the
// coordinate's direction, +1; else -1). Horizontal lines at y, vertical at x.
struct Span {
  Rational from, to;  // from < to
  int direction;      // +1 along increasing coordinate, -1 against
};

using Lines = std::map<Rational, std::vector<Span>>;

// The boundary left on one line once opposite sides cancel: elementary pieces between
// consecutive ends, each kept where the directions covering it do not sum to zero, merged.
std::vector<Span> uncancelled(const std::vector<Span>& spans) {
  std::set<Rational> ends;
  for (const Span& s : spans) {
    ends.insert(s.from);
    ends.insert(s.to);
  }
  const std::vector<Rational> cut(ends.begin(), ends.end());
  std::vector<Span> out;
  for (std::size_t i = 0; i + 1 < cut.size(); ++i) {
    int net = 0;
    for (const Span& s : spans) {
      if (s.from <= cut[i] && cut[i + 1] <= s.to) net += s.direction;
    }
    if (net == 0) continue;
    const int direction = net > 0 ? 1 : -1;
    if (!out.empty() && out.back().to == cut[i] && out.back().direction == direction) {
      out.back().to = cut[i + 1];
    } else {
      out.push_back(Span{cut[i], cut[i + 1], direction});
    }
  }
  return out;
}

struct Edge {
  Point2 a, b;
};

// Directed boundary edges of the union: interior on the left.
std::vector<Edge> boundary_edges(const std::vector<Rectangle>& rectangles) {
  Lines horizontal, vertical;
  for (const Rectangle& r : rectangles) {
    horizontal[r.y0].push_back(Span{r.x0, r.x1, +1});  // bottom, left to right
    horizontal[r.y1].push_back(Span{r.x0, r.x1, -1});  // top, right to left
    vertical[r.x1].push_back(Span{r.y0, r.y1, +1});    // right side, upwards
    vertical[r.x0].push_back(Span{r.y0, r.y1, -1});    // left side, downwards
  }
  std::vector<Edge> out;
  for (const auto& [y, spans] : horizontal) {
    for (const Span& s : uncancelled(spans)) {
      const Point2 a{s.from, y}, b{s.to, y};
      out.push_back(s.direction > 0 ? Edge{a, b} : Edge{b, a});
    }
  }
  for (const auto& [x, spans] : vertical) {
    for (const Span& s : uncancelled(spans)) {
      const Point2 a{x, s.from}, b{x, s.to};
      out.push_back(s.direction > 0 ? Edge{a, b} : Edge{b, a});
    }
  }
  return out;
}

bool point_less(const Point2& p, const Point2& q) {
  return p.x < q.x || (p.x == q.x && p.y < q.y);
}

// The turn from direction `in` to direction `out` (axis-aligned): 1 left, 0 straight, -1 right,
// 2 back.
int turn(const Point2& in, const Point2& out) {
  const Rational cross = in.x * out.y - in.y * out.x;
  const Rational dot = in.x * out.x + in.y * out.y;
  if (cross > 0) return 1;
  if (cross < 0) return -1;
  return dot > 0 ? 0 : 2;
}

// Consecutive collinear vertices dropped (the sides of cells of one size along a straight run).
Ring without_collinear(const Ring& ring) {
  Ring out;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& prev = ring[(i + n - 1) % n];
    const Point2& next = ring[(i + 1) % n];
    if (geom::orientation(prev, ring[i], next) != 0) out.push_back(ring[i]);
  }
  return out;
}

// The rings of the edges: at a corner where two parts of the union touch (two edges leave one
// point), the left turn is taken, which keeps each part's ring to itself.
std::vector<Ring> trace(const std::vector<Edge>& edges) {
  using Key = std::pair<Rational, Rational>;
  std::map<Key, std::vector<std::size_t>> leaving;
  for (std::size_t i = 0; i < edges.size(); ++i) leaving[{edges[i].a.x, edges[i].a.y}].push_back(i);
  std::vector<bool> used(edges.size(), false);
  std::vector<Ring> rings;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    Ring ring;
    std::size_t e = start;
    while (!used[e]) {
      used[e] = true;
      ring.push_back(edges[e].a);
      const Point2 in{edges[e].b.x - edges[e].a.x, edges[e].b.y - edges[e].a.y};
      std::size_t next = e;
      int best = -3;
      for (std::size_t c : leaving[{edges[e].b.x, edges[e].b.y}]) {
        if (used[c]) continue;
        const Point2 out{edges[c].b.x - edges[c].a.x, edges[c].b.y - edges[c].a.y};
        const int t = turn(in, out);
        const int rank = t == 1 ? 2 : t == 0 ? 1 : t == -1 ? 0 : -1;
        if (rank > best) {
          best = rank;
          next = c;
        }
      }
      if (next == e) break;  // closed
      e = next;
    }
    rings.push_back(without_collinear(ring));
  }
  return rings;
}

}  // namespace

std::vector<PolygonWithHoles> rectangle_union(const std::vector<Rectangle>& rectangles) {
  std::vector<PolygonWithHoles> polygons;
  std::vector<Ring> holes;
  for (Ring& ring : trace(boundary_edges(rectangles))) {
    if (ring.size() < 4) continue;
    if (geom::twice_signed_area(ring) > 0) {
      polygons.push_back(PolygonWithHoles{std::move(ring), {}});
    } else {
      holes.push_back(std::move(ring));
    }
  }
  // Each hole goes to the smallest outer ring around it, tested at a point just inside the hole
  // beside its first side's middle (off every side: the sides lie on the rectangles' lines, and
  // the point is a quarter of the shortest side away from its own).
  Rational shortest = -1;
  for (const Rectangle& r : rectangles) {
    for (const Rational& s : {Rational(r.x1 - r.x0), Rational(r.y1 - r.y0)})
      if (shortest < 0 || s < shortest) shortest = s;
  }
  for (Ring& hole : holes) {
    const Point2& a = hole[0];
    const Point2& b = hole[1];
    // A clockwise ring has the union on its left and the hole on its right.
    const Point2 dir{b.x - a.x, b.y - a.y};
    const Rational len = abs(dir.x) + abs(dir.y);  // axis-aligned: the side's length
    const Point2 right{dir.y / len, -dir.x / len};
    const Point2 probe{(a.x + b.x) / 2 + right.x * shortest / 4,
                       (a.y + b.y) / 2 + right.y * shortest / 4};
    PolygonWithHoles* around = nullptr;
    Rational around_area = 0;
    for (PolygonWithHoles& p : polygons) {
      if (geom::side_of_ring(probe, p.outer) != geom::Side::Inside) continue;
      const Rational area = geom::twice_signed_area(p.outer);
      if (!around || area < around_area) {
        around = &p;
        around_area = area;
      }
    }
    if (around) around->holes.push_back(std::move(hole));
  }
  std::sort(polygons.begin(), polygons.end(),
            [](const PolygonWithHoles& p, const PolygonWithHoles& q) {
              return point_less(p.outer.front(), q.outer.front());
            });
  return polygons;
}

double boundary_length(const std::vector<PolygonWithHoles>& polygons) {
  double total = 0;
  const auto ring_length = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      total += std::hypot(to_double(b.x - a.x), to_double(b.y - a.y));
    }
  };
  for (const PolygonWithHoles& p : polygons) {
    ring_length(p.outer);
    for (const Ring& h : p.holes) ring_length(h);
  }
  return total;
}

}  // namespace cagecheck::detail
