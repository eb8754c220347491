#include "geometry/convex_clip.hpp"

#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <deque>

namespace cagecheck::detail {

Ring clipped_convex(const Ring& ring, const HalfPlane& h) {
  Ring cut;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % ring.size()];
    const Rational vp = h.value(p);
    const Rational vq = h.value(q);
    if (vp <= 0) cut.push_back(p);
    if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
      const Rational t = vp / (vp - vq);
      cut.push_back(Point2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  Ring out;  // a clip through a corner gives it twice
  for (const Point2& p : cut) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

namespace {

// 0 for normals at angles in [0, pi), 1 for [pi, 2 pi).
int half_of(const HalfPlane& h) {
  return h.b > 0 || (h.b == 0 && h.a > 0) ? 0 : 1;
}

Rational cross(const HalfPlane& u, const HalfPlane& v) {
  return u.a * v.b - u.b * v.a;
}

// Counter-clockwise order of the normals from angle 0.
bool before(const HalfPlane& u, const HalfPlane& v) {
  const int hu = half_of(u), hv = half_of(v);
  if (hu != hv) return hu < hv;
  return cross(u, v) > 0;
}

// Same direction (positive multiples).
bool same_direction(const HalfPlane& u, const HalfPlane& v) {
  return half_of(u) == half_of(v) && cross(u, v) == 0;
}

// v = k u with k > 0: v's half-plane inside u's iff v.c <= k u.c.
bool tighter(const HalfPlane& v, const HalfPlane& u) {
  const Rational k = u.a != 0 ? Rational(v.a / u.a) : Rational(v.b / u.b);
  return v.c < k * u.c;
}

// The meeting point of two lines that are not parallel.
Point2 meeting(const HalfPlane& u, const HalfPlane& v) {
  const Rational det = cross(u, v);
  return Point2{(u.c * v.b - v.c * u.b) / det, (u.a * v.c - v.a * u.c) / det};
}

bool outside(const HalfPlane& h, const Point2& p) {
  return h.value(p) > 0;
}

}  // namespace

// Sort-and-sweep (the deque form): the lines by the angle of their normals, the tightest of
// each direction kept; each new line pops from both ends of the deque the lines whose last corner
// it cuts off; at the end the two ends trim each other. Every corner is the meeting point of two
// neighbouring lines of the deque, and the ring they make, when its corners turn left, is the
// intersection of the deque's half-planes. That it lies in every other half-plane too is checked
// at the one corner each could cut first: the corner between the two deque lines whose normals
// bracket its own (the extreme one in its direction), found for all of them in one pass, both
// sequences in angular order.
std::optional<Ring> half_plane_polygon(std::vector<HalfPlane> planes) {
  std::stable_sort(planes.begin(), planes.end(), before);
  std::vector<HalfPlane> lines;
  for (const HalfPlane& h : planes) {
    if (h.a == 0 && h.b == 0) {
      if (h.c < 0) return std::nullopt;  // 0 <= c fails everywhere
      continue;
    }
    if (!lines.empty() && same_direction(lines.back(), h)) {
      if (tighter(h, lines.back())) lines.back() = h;
      continue;
    }
    lines.push_back(h);
  }
  if (lines.size() < 3) return std::nullopt;
  std::deque<HalfPlane> dq;
  for (const HalfPlane& h : lines) {
    while (dq.size() >= 2 && outside(h, meeting(dq[dq.size() - 2], dq.back()))) dq.pop_back();
    while (dq.size() >= 2 && outside(h, meeting(dq[0], dq[1]))) dq.pop_front();
    if (!dq.empty() && !(cross(dq.back(), h) > 0)) return std::nullopt;
    dq.push_back(h);
  }
  while (dq.size() >= 3 && outside(dq.front(), meeting(dq[dq.size() - 2], dq.back())))
    dq.pop_back();
  while (dq.size() >= 3 && outside(dq.back(), meeting(dq[0], dq[1]))) dq.pop_front();
  const std::size_t n = dq.size();
  if (n < 3) return std::nullopt;
  // The deque from its smallest angle on; each neighbour pair less than a half turn apart.
  std::vector<HalfPlane> edges(dq.begin(), dq.end());
  std::rotate(edges.begin(), std::min_element(edges.begin(), edges.end(), before), edges.end());
  Ring ring;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(cross(edges[i], edges[(i + 1) % n]) > 0)) return std::nullopt;
    ring.push_back(meeting(edges[i], edges[(i + 1) % n]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (geom::orientation(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) <= 0) return std::nullopt;
  }
  // Corner i lies between edges i and i + 1: extreme for the normals from edge i's to edge
  // i + 1's; a normal before edge 0's is in the last corner's range.
  std::size_t t = n - 1;
  bool past_first = false;
  for (const HalfPlane& h : lines) {
    if (!past_first && !before(h, edges[0])) {
      past_first = true;
      t = 0;
    }
    while (past_first && t + 1 < n && !before(h, edges[t + 1])) ++t;
    if (outside(h, ring[t])) return std::nullopt;
  }
  return ring;
}

}  // namespace cagecheck::detail
