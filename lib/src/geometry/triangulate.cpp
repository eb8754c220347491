// Ear clipping after bridging holes (the standard construction, e.g. Eberly, "Triangulation by
// ear clipping"), every decision an exact orientation test on rationals.
#include "geometry/triangulate.hpp"

#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace cagecheck::detail {
namespace {

using geom::orientation;

// The vertex with the largest x (the largest y among those).
std::size_t rightmost(const Ring& ring) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i) {
    if (ring[i].x > ring[best].x || (ring[i].x == ring[best].x && ring[i].y > ring[best].y))
      best = i;
  }
  return best;
}

// p in the closed triangle a, b, c (counter-clockwise).
bool in_closed_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return orientation(a, b, p) >= 0 && orientation(b, c, p) >= 0 && orientation(c, a, p) >= 0;
}

// Where the ray from m in direction +x first meets the chain: the smallest x >= m.x at height
// m.y, and an index of the chain vertex the bridge goes to.
struct RayHit {
  Rational x;
  std::size_t vertex;  // a chain vertex at the hit, or the edge's endpoint with the larger x
  bool at_vertex;
};

std::optional<RayHit> first_hit(const std::vector<Point2>& chain, const Point2& m) {
  std::optional<RayHit> best;
  const std::size_t n = chain.size();
  auto offer = [&](const Rational& x, std::size_t vertex, bool at_vertex) {
    if (x < m.x) return;
    if (!best || x < best->x || (x == best->x && at_vertex && !best->at_vertex))
      best = RayHit{x, vertex, at_vertex};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = chain[i];
    const Point2& b = chain[(i + 1) % n];
    if (a.y == m.y) offer(a.x, i, true);
    if ((a.y < m.y && m.y < b.y) || (b.y < m.y && m.y < a.y)) {
      const Rational x = a.x + (m.y - a.y) * (b.x - a.x) / (b.y - a.y);
      offer(x, a.x > b.x ? i : (i + 1) % n, false);
    }
  }
  return best;
}

// The chain vertex the hole's rightmost vertex m can be joined to: the ray's hit, or, when a
// reflex vertex lies in the triangle (m, hit, candidate), the one of those at the smallest angle
// from the ray (then the nearest), which m sees.
std::size_t visible_vertex(const std::vector<Point2>& chain, const Point2& m) {
  const std::optional<RayHit> hit = first_hit(chain, m);
  if (!hit) throw std::runtime_error("triangulate: a hole is not inside the outer ring");
  if (hit->at_vertex) return hit->vertex;
  const Point2 i{hit->x, m.y};
  const Point2& p = chain[hit->vertex];
  // The triangle m, i, p counter-clockwise (p above or below the ray).
  const bool above = p.y > m.y;
  const Point2& t1 = above ? i : p;
  const Point2& t2 = above ? p : i;
  std::size_t best = hit->vertex;
  const std::size_t n = chain.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& v = chain[k];
    if (k == hit->vertex || v == p) continue;
    const bool reflex = orientation(chain[(k + n - 1) % n], v, chain[(k + 1) % n]) < 0;
    if (!reflex || !in_closed_triangle(v, m, t1, t2) || v == m) continue;
    // Smaller angle to the ray: |dy_v| / dx_v < |dy_b| / dx_b, compared without division.
    const Point2& b = chain[best];
    const Rational lhs = abs(v.y - m.y) * (b.x - m.x), rhs = abs(b.y - m.y) * (v.x - m.x);
    const Rational dv = (v.x - m.x) * (v.x - m.x) + (v.y - m.y) * (v.y - m.y);
    const Rational db = (b.x - m.x) * (b.x - m.x) + (b.y - m.y) * (b.y - m.y);
    if (lhs < rhs || (lhs == rhs && dv < db)) best = k;
  }
  return best;
}

// Strictly left of the line a -> b, or on it.
bool left(const Point2& a, const Point2& b, const Point2& c) {
  return orientation(a, b, c) > 0;
}
bool left_on(const Point2& a, const Point2& b, const Point2& c) {
  return orientation(a, b, c) >= 0;
}

// A segment from chain vertex k towards `to` starts into the polygon's interior: `to` lies in
// the corner's cone (O'Rourke's InCone; for a vertex that bridges make appear twice, each copy
// has its own cone).
bool in_cone(const std::vector<Point2>& v, std::size_t k, const Point2& to) {
  const std::size_t n = v.size();
  const Point2& p = v[(k + n - 1) % n];
  const Point2& q = v[(k + 1) % n];
  const Point2& at = v[k];
  if (left_on(at, q, p)) return left(at, to, p) && left(to, at, q);
  return !(left_on(at, to, q) && left_on(to, at, p));
}

// The outer chain with one hole spliced in along a bridge: ..., p, m, (hole from m, clockwise),
// m, p, ... — a weakly simple chain whose two bridge edges coincide.
void splice_hole(std::vector<Point2>& chain, const Ring& hole) {
  const std::size_t mi = rightmost(hole);
  std::size_t pi = visible_vertex(chain, hole[mi]);
  // A vertex that earlier bridges made appear twice: the bridge leaves from the copy whose
  // corner it starts into.
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (chain[k] == chain[pi] && in_cone(chain, k, hole[mi])) {
      pi = k;
      break;
    }
  }
  std::vector<Point2> out(chain.begin(), chain.begin() + static_cast<long>(pi) + 1);
  for (std::size_t k = 0; k <= hole.size(); ++k) out.push_back(hole[(mi + k) % hole.size()]);
  out.push_back(chain[pi]);
  out.insert(out.end(), chain.begin() + static_cast<long>(pi) + 1, chain.end());
  chain = std::move(out);
}

// An ear at k: a strictly convex corner whose closed triangle holds no other vertex of the chain
// (copies of its own corners, made by bridges, aside).
bool is_ear(const std::vector<Point2>& v, std::size_t k) {
  const std::size_t n = v.size();
  const Point2& a = v[(k + n - 1) % n];
  const Point2& b = v[k];
  const Point2& c = v[(k + 1) % n];
  if (orientation(a, b, c) <= 0) return false;
  for (const Point2& p : v) {
    if (p == a || p == b || p == c) continue;
    if (in_closed_triangle(p, a, b, c)) return false;
  }
  return true;
}

// The segment a-b properly crosses c-d (at one point interior to both).
bool properly_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return orientation(a, b, c) * orientation(a, b, d) < 0 &&
         orientation(c, d, a) * orientation(c, d, b) < 0;
}

// p on the closed segment a-b.
bool on_segment(const Point2& p, const Point2& a, const Point2& b) {
  if (orientation(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// The chain's vertices i and j can be joined by a diagonal: it starts into the polygon's
// interior at both ends (inside the corner's cone, O'Rourke's InCone), meets no other vertex
// (copies of its ends aside) and crosses no edge.
bool is_diagonal(const std::vector<Point2>& v, std::size_t i, std::size_t j) {
  const std::size_t n = v.size();
  const Point2& a = v[i];
  const Point2& b = v[j];
  if (a == b) return false;
  if (!in_cone(v, i, b) || !in_cone(v, j, a)) return false;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& c = v[k];
    const Point2& d = v[(k + 1) % n];
    if (c != a && c != b && on_segment(c, a, b)) return false;
    if (properly_cross(a, b, c, d)) return false;
  }
  return true;
}

std::vector<Ring> clip_ears(std::vector<Point2> chain);

// No ear is left (exact collinearities across bridges can leave only triangles with a vertex on
// an edge, which a tiling may not have): split the chain along a diagonal and go on in both
// parts. A polygon with four or more corners always has one.
std::vector<Ring> split_at_diagonal(const std::vector<Point2>& chain) {
  const std::size_t n = chain.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if ((j + 1) % n == i || !is_diagonal(chain, i, j)) continue;
      std::vector<Point2> first(chain.begin() + static_cast<long>(i),
                                chain.begin() + static_cast<long>(j) + 1);
      std::vector<Point2> second(chain.begin() + static_cast<long>(j), chain.end());
      second.insert(second.end(), chain.begin(), chain.begin() + static_cast<long>(i) + 1);
      std::vector<Ring> out = clip_ears(std::move(first));
      std::vector<Ring> more = clip_ears(std::move(second));
      out.insert(out.end(), more.begin(), more.end());
      return out;
    }
  }
  std::string left_over;
  for (const Point2& p : chain) left_over += " (" + to_string(p.x) + ", " + to_string(p.y) + ")";
  throw std::runtime_error("triangulate: no ear and no diagonal left (the polygon is not simple):" +
                           left_over);
}

std::vector<Ring> clip_ears(std::vector<Point2> chain) {
  std::vector<Ring> out;
  while (chain.size() > 3) {
    std::optional<std::size_t> cut;
    for (std::size_t k = 0; k < chain.size() && !cut; ++k) {
      if (is_ear(chain, k)) cut = k;
    }
    if (!cut) {
      std::vector<Ring> rest = split_at_diagonal(chain);
      out.insert(out.end(), rest.begin(), rest.end());
      return out;
    }
    const std::size_t n = chain.size();
    out.push_back(Ring{chain[(*cut + n - 1) % n], chain[*cut], chain[(*cut + 1) % n]});
    chain.erase(chain.begin() + static_cast<long>(*cut));
  }
  if (chain.size() == 3 && orientation(chain[0], chain[1], chain[2]) > 0) out.push_back(chain);
  return out;
}

}  // namespace

std::vector<Ring> ear_clipped_triangles(const PolygonWithHoles& polygon) {
  std::vector<Point2> chain = geom::oriented(polygon.outer, true);
  std::vector<Ring> holes;
  for (const Ring& h : polygon.holes) holes.push_back(geom::oriented(h, false));
  // Holes from the rightmost first, so that each bridge meets only the outer ring and holes
  // already spliced (the ray from a hole's rightmost vertex goes right, past no other hole).
  std::sort(holes.begin(), holes.end(),
            [](const Ring& a, const Ring& b) { return a[rightmost(a)].x > b[rightmost(b)].x; });
  for (const Ring& h : holes) splice_hole(chain, h);
  std::vector<Ring> out = clip_ears(std::move(chain));
  if (out.empty())
    throw std::runtime_error("triangulate: no triangles for a polygon of nonzero area");
  return out;
}

}  // namespace cagecheck::detail
