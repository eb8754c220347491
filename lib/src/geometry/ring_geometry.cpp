#include "geometry/ring_geometry.hpp"

#include "geometry/quick_double.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace cagecheck::geom {
namespace {

Rational cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

int sign(const Rational& v) {
  return sgn(v);
}

// c lies on the closed segment [a, b], given that a, b, c are collinear.
bool on_collinear_segment(const Point2& a, const Point2& b, const Point2& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

}  // namespace

std::optional<std::pair<int, int>> first_touching_edges(const Ring& a, const Ring& b,
                                                        const std::function<bool(int, int)>& skip) {
  // Edges of both rings sorted by their smallest x; each edge is tested only against the edges
  // that start (in x) before it ends, in both directions between the rings.
  struct Edge {
    const Ring* ring;
    int index;
    Rational x_min, x_max;
  };
  std::vector<Edge> edges;
  auto add = [&edges](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2& p = r[i];
      const Point2& q = r[(i + 1) % r.size()];
      edges.push_back(Edge{&r, static_cast<int>(i), std::min(p.x, q.x), std::max(p.x, q.x)});
    }
  };
  add(a);
  const bool same = &a == &b;
  if (!same) add(b);
  std::sort(edges.begin(), edges.end(),
            [](const Edge& u, const Edge& v) { return u.x_min < v.x_min; });
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    for (std::size_t l = k + 1; l < edges.size() && edges[l].x_min <= e.x_max; ++l) {
      const Edge& f = edges[l];
      if (!same && e.ring == f.ring) continue;
      const Edge& from_a = (same || e.ring == &a) ? e : f;
      const Edge& from_b = (&from_a == &e) ? f : e;
      if (skip(from_a.index, from_b.index)) continue;
      const Ring& ra = *from_a.ring;
      const Ring& rb = *from_b.ring;
      const std::size_t i = static_cast<std::size_t>(from_a.index);
      const std::size_t j = static_cast<std::size_t>(from_b.index);
      if (segments_intersect(ra[i], ra[(i + 1) % ra.size()], rb[j], rb[(j + 1) % rb.size()])) {
        return std::make_pair(from_a.index, from_b.index);
      }
    }
  }
  return std::nullopt;
}

// A floating-point filter before the exact sign (the sign is the same, only found sooner). With
// u = 2^-52, every coordinate converted with relative error below 3 u (detail::quick_double) and
// S the largest |coordinate|, each difference errs by at most 7 u S (2 * 3 u S converting, u S
// rounding), each product of two differences (each at most 2 S) by 30 u S^2 and the determinant
// by 64 u S^2 including every rounding; beyond 80 u S^2 its sign is the exact one. S is kept in
// [1e-140, 1e140] so that nothing overflows and underflow (absolute 1e-308) stays far below the
// bound; outside, and whenever the determinant is within the bound, the exact rationals decide.
bool polar_less(const Point2& p, const Point2& a, const Point2& b) {
  const Rational ax = a.x - p.x, ay = a.y - p.y, bx = b.x - p.x, by = b.y - p.y;
  const auto upper = [](const Rational& x, const Rational& y) {
    return y > 0 || (y == 0 && x >= 0);
  };
  const bool ua = upper(ax, ay), ub = upper(bx, by);
  if (ua != ub) return ua;
  const Rational cross = ax * by - ay * bx;
  if (cross != 0) return cross > 0;
  return ax * ax + ay * ay < bx * bx + by * by;
}

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  // Repeated points (edges that share an end, common in the tiling and crossing tests) are the
  // one degenerate case the filter cannot decide; comparing them costs far less than the exact
  // determinant.
  if (a == b || b == c || a == c) return 0;
  using detail::quick_double;
  const double ax = quick_double(a.x), ay = quick_double(a.y), bx = quick_double(b.x),
               by = quick_double(b.y);
  const double cx = quick_double(c.x), cy = quick_double(c.y);
  const double s = std::max(
      {std::fabs(ax), std::fabs(ay), std::fabs(bx), std::fabs(by), std::fabs(cx), std::fabs(cy)});
  if (s >= 1e-140 && s <= 1e140) {
    const double det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    const double bound = 80 * 0x1p-52 * s * s;
    if (det > bound) return 1;
    if (det < -bound) return -1;
  }
  // The filter fails where the points are (nearly) collinear, most often exactly so along an axis
  // (hand-written walls, plates and slots): the determinant is P - Q with P = (bx - ax)(cy - ay)
  // and Q = (by - ay)(cx - ax), and where P or Q is zero, or they have opposite signs, the signs of
  // the four differences (comparisons, no products) decide it exactly.
  const auto side = [](const Rational& u, const Rational& v) {
    const int c = cmp(u, v);
    return (c > 0) - (c < 0);
  };
  const int p = side(b.x, a.x) * side(c.y, a.y);
  const int q = side(b.y, a.y) * side(c.x, a.x);
  if (p != q || p == 0) return (p > q) - (p < q);
  return sign(cross(a, b, c));
}

Rational twice_signed_area(const Ring& ring) {
  // A triangle (the tiling checks sum many): one cross product, two products instead of six.
  if (ring.size() == 3) return cross(ring[0], ring[1], ring[2]);
  Rational sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % ring.size()];
    sum += p.x * q.y - q.x * p.y;
  }
  return sum;
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  if (o1 == 0 && on_collinear_segment(a, b, c)) return true;
  if (o2 == 0 && on_collinear_segment(a, b, d)) return true;
  if (o3 == 0 && on_collinear_segment(c, d, a)) return true;
  if (o4 == 0 && on_collinear_segment(c, d, b)) return true;
  return false;
}

Rational squared_distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Rational dx = b.x - a.x;
  const Rational dy = b.y - a.y;
  const Rational len2 = dx * dx + dy * dy;
  const Rational px = p.x - a.x;
  const Rational py = p.y - a.y;
  if (len2 == 0) return px * px + py * py;
  Rational t = (px * dx + py * dy) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Rational ex = px - t * dx;
  const Rational ey = py - t * dy;
  return ex * ex + ey * ey;
}

Rational squared_distance_to_boundary(const Point2& a, const Point2& b,
                                      const PolygonWithHoles& polygon) {
  std::optional<Rational> best;
  const auto edges_of = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point2& c = ring[k];
      const Point2& d = ring[(k + 1) % ring.size()];
      if (segments_intersect(a, b, c, d)) {
        best = Rational(0);
        return;
      }
      for (const Rational& d2 :
           {squared_distance_to_segment(a, c, d), squared_distance_to_segment(b, c, d),
            squared_distance_to_segment(c, a, b), squared_distance_to_segment(d, a, b)}) {
        if (!best || d2 < *best) best = d2;
      }
    }
  };
  edges_of(polygon.outer);
  for (const Ring& hole : polygon.holes) {
    if (best && *best == 0) break;
    edges_of(hole);
  }
  return best.value_or(Rational(0));
}

Side side_of_ring(const Point2& p, const Ring& ring) {
  // Crossing number with the half-open rule on y; boundary detected exactly first.
  bool inside = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    const bool a_above = a.y > p.y;
    const bool b_above = b.y > p.y;
    // The orientation is needed only where p may lie on the edge (inside its box) or the edge
    // straddles p's height; comparisons rule out the other edges.
    const bool in_box = (a_above != b_above || a.y == p.y || b.y == p.y) &&
                        std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x);
    if (a_above == b_above && !in_box) continue;
    const int o = orientation(a, b, p);
    if (o == 0 && in_box) return Side::OnBoundary;  // collinear and inside the edge's box
    if (a_above != b_above) {
      // x-coordinate of the crossing compared with p.x, without division sign issues.
      const bool upward = b.y > a.y;
      if ((upward && o > 0) || (!upward && o < 0)) inside = !inside;
    }
  }
  return inside ? Side::Inside : Side::Outside;
}

Side side_of_polygon(const Point2& p, const PolygonWithHoles& polygon) {
  const Side outer = side_of_ring(p, polygon.outer);
  if (outer != Side::Inside) return outer;
  for (const Ring& hole : polygon.holes) {
    const Side s = side_of_ring(p, hole);
    if (s == Side::OnBoundary) return Side::OnBoundary;
    if (s == Side::Inside) return Side::Outside;
  }
  return Side::Inside;
}

std::string RingDefect::describe() const {
  switch (kind) {
    case Kind::TooFewVertices:
      return "a polygon needs at least 3 distinct vertices, found " + std::to_string(first);
    case Kind::ZeroArea:
      return "the polygon has zero area (all vertices on one line)";
    case Kind::SelfIntersection:
      return "the polygon intersects itself: edge " + std::to_string(first) + " touches edge " +
             std::to_string(second);
  }
  return {};
}

Ring without_repeated_vertices(const Ring& ring) {
  Ring out;
  for (const Point2& p : ring) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

Ring left_turning_corners(const Ring& ring) {
  Ring out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& before = ring[(i + ring.size() - 1) % ring.size()];
    const Point2& after = ring[(i + 1) % ring.size()];
    if (orientation(before, ring[i], after) > 0) out.push_back(ring[i]);
  }
  return out;
}

std::optional<RingDefect> ring_defect(const Ring& ring) {
  using Kind = RingDefect::Kind;
  const int n = static_cast<int>(ring.size());
  if (n < 3) return RingDefect{Kind::TooFewVertices, n, -1};
  // All vertices on one line: zero area, said as such rather than as a fold-back.
  bool collinear = true;
  for (int i = 2; i < n && collinear; ++i) collinear = orientation(ring[0], ring[1], ring[i]) == 0;
  if (collinear) return RingDefect{Kind::ZeroArea, -1, -1};
  for (int i = 0; i < n; ++i) {
    // Adjacent edges i and i+1 share vertex i+1; they overlap when they fold back.
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % n];
    const Point2& c = ring[(i + 2) % n];
    if (orientation(a, b, c) == 0) {
      const Rational dot = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y);
      if (dot < 0) return RingDefect{Kind::SelfIntersection, i, (i + 1) % n};
    }
  }
  // Non-adjacent edges: only pairs whose x-ranges overlap can touch (sweep over sorted edges).
  const auto pair = first_touching_edges(
      ring, ring, [n](int i, int j) { return i == j || (i + 1) % n == j || (j + 1) % n == i; });
  if (pair)
    return RingDefect{Kind::SelfIntersection, std::min(pair->first, pair->second),
                      std::max(pair->first, pair->second)};
  // A simple polygon that is not degenerate has nonzero area; keep the check as a guard.
  if (twice_signed_area(ring) == 0) return RingDefect{Kind::ZeroArea, -1, -1};
  return std::nullopt;
}

std::optional<std::pair<int, int>> rings_touch(const Ring& a, const Ring& b) {
  return first_touching_edges(a, b, [](int, int) { return false; });
}

Ring oriented(const Ring& ring, bool ccw) {
  const bool is_ccw = twice_signed_area(ring) > 0;
  if (is_ccw == ccw) return ring;
  return Ring(ring.rbegin(), ring.rend());
}

PolygonWithHoles body_frame(const PolygonWithHoles& object, const Point2& reference) {
  PolygonWithHoles body = object;
  auto shift = [&](Ring& ring) {
    for (Point2& p : ring) p = Point2{p.x - reference.x, p.y - reference.y};
  };
  shift(body.outer);
  for (Ring& hole : body.holes) shift(hole);
  return body;
}

Point2 area_centroid(const PolygonWithHoles& polygon) {
  // Sum of signed triangle moments; holes are clockwise, so they subtract themselves.
  Rational twice_area = 0;
  Rational cx = 0;
  Rational cy = 0;
  auto accumulate = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2& p = ring[i];
      const Point2& q = ring[(i + 1) % ring.size()];
      const Rational w = p.x * q.y - q.x * p.y;
      twice_area += w;
      cx += (p.x + q.x) * w;
      cy += (p.y + q.y) * w;
    }
  };
  accumulate(oriented(polygon.outer, true));
  for (const Ring& hole : polygon.holes) accumulate(oriented(hole, false));
  if (twice_area == 0) throw std::invalid_argument("area_centroid: zero area");
  // centroid = (1 / (6 A)) * sum, and twice_area = 2 A.
  return Point2{cx / (3 * twice_area), cy / (3 * twice_area)};
}

BoundingBox bounding_box(const std::vector<Point2>& points) {
  BoundingBox b{points.front().x, points.front().y, points.front().x, points.front().y};
  for (const Point2& p : points) {
    b.xmin = std::min(b.xmin, p.x);
    b.xmax = std::max(b.xmax, p.x);
    b.ymin = std::min(b.ymin, p.y);
    b.ymax = std::max(b.ymax, p.y);
  }
  return b;
}

}  // namespace cagecheck::geom
