#include "slice/holed_body.hpp"

#include "slice/cobstacle.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/convex_overlap.hpp"
#include "geometry/convex_pieces.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {

std::optional<HoledBody> holed_body(const PolygonWithHoles& body) {
  if (body.holes.empty()) return std::nullopt;
  HoledBody out;
  for (const Ring& h : body.holes) {
    Ring ccw = geom::oriented(h, true);
    if (!strictly_convex_ccw(ccw)) return std::nullopt;
    out.holes.push_back(std::move(ccw));
  }
  out.filled_pieces = merged_convex(triangulate(PolygonWithHoles{body.outer, {}}));
  return out;
}

// x - P lies in Y iff x - p does for each corner p of P (both convex), iff for each edge a -> b of
// Y, d = b - a: cross(d, x - p - a) >= 0 for every p, that is cross(d, x - a) >= max_p cross(d, p)
// (>= 0: P holds the origin). The half-planes meet in a polygon found at once where they have
// one with interior; otherwise (nothing, a segment or a point left) Y is clipped by each in turn,
// exactly, to tell which.
namespace {

// max over the corners q of the convex ring p of cross(d, q), at least 0. Along a convex ring a
// linear function rises to its largest value and falls back, level only along a side at the top
// or the bottom: a corner no lower than its two neighbours and higher than one of them is a
// largest one (docs/theory.md, "Objects with convex holes"). Doubles pick the candidate, three
// exact values confirm it; where they do not, every corner is tried, exactly.
Rational reach_towards(const Rational& dx, const Rational& dy, const Ring& p,
                       const std::vector<std::pair<double, double>>& near) {
  const auto exact = [&](std::size_t k) { return Rational(dx * p[k].y - dy * p[k].x); };
  const double fx = dx.get_d(), fy = dy.get_d();
  std::size_t best = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (fx * near[k].second - fy * near[k].first > fx * near[best].second - fy * near[best].first)
      best = k;
  }
  if (p.size() >= 3) {
    const Rational top = exact(best);
    const Rational after = exact((best + 1) % p.size());
    const Rational before = exact((best + p.size() - 1) % p.size());
    if (after <= top && before <= top && (after < top || before < top))
      return std::max(Rational(0), top);
  }
  Rational reach = 0;
  for (std::size_t k = 0; k < p.size(); ++k) reach = std::max(reach, exact(k));
  return reach;
}

}  // namespace

std::optional<Ring> swept_inside(const Ring& y, const Ring& p) {
  std::vector<std::pair<double, double>> near;
  near.reserve(p.size());
  for (const Point2& q : p) near.emplace_back(q.x.get_d(), q.y.get_d());
  std::vector<HalfPlane> planes;
  planes.reserve(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const Point2& a = y[i];
    const Point2& b = y[(i + 1) % y.size()];
    const Rational dx = b.x - a.x, dy = b.y - a.y;
    const Rational reach = reach_towards(dx, dy, p, near);
    // cross(d, x - a) = dx (x.y - a.y) - dy (x.x - a.x) >= reach, as a x + b y <= c:
    planes.push_back(HalfPlane{dy, -dx, dy * a.x - dx * a.y - reach});
  }
  if (std::optional<Ring> polygon = half_plane_polygon(planes)) return polygon;
  Ring left = y;
  for (std::size_t i = 0; i < planes.size() && left.size() >= 3; ++i)
    left = clipped_convex(left, planes[i]);
  // Clipping keeps corners on a line and may leave collinear ones: only strict turns count.
  const Ring corners = geom::left_turning_corners(left);
  if (corners.size() >= 3) return corners;
  if (left.empty()) return Ring{};
  return std::nullopt;  // a segment or a point
}

void append_hole_boundary(const Ring& hole, std::vector<BoundarySegment>& out) {
  for (std::size_t i = 0; i < hole.size(); ++i) {
    out.push_back(
        BoundarySegment{to_kernel(hole[i]), to_kernel(hole[(i + 1) % hole.size()]), 0, 1});
  }
}

// An edge a -> b of the piece, d = b - a, has outward normal (d.y, -d.x); reflected through the
// origin it turns into the edge -a -> -b with normal (-d.y, d.x).
std::vector<double> reflected_normals(const Ring& piece) {
  std::vector<double> angles;
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const Point2& a = piece[i];
    const Point2& b = piece[(i + 1) % piece.size()];
    angles.push_back(std::atan2(to_double(b.x - a.x), to_double(a.y - b.y)));
  }
  return angles;
}

namespace {

Ring reflected(const Ring& ring) {
  Ring out;
  out.reserve(ring.size());
  for (const Point2& p : ring) out.push_back(Point2{-p.x, -p.y});
  return out;  // a point reflection keeps counter-clockwise rings so
}

// The disc polygon summed with -piece: reaching the circle at the sides' normals when asked.
Ring disc_for(const RobotDisc& disc, const Ring* facing_piece) {
  return facing_piece ? disc_polygon(disc.radius, disc.directions, disc.bound,
                                     reflected_normals(*facing_piece))
                      : disc_polygon(disc.radius, disc.directions, disc.bound);
}

std::vector<BoundarySegment> piece_boundary(const ConvexPiece& piece) {
  std::vector<BoundarySegment> out;
  append_piece_boundary(piece, out);
  return out;
}

}  // namespace

// With every hole H convex and strictly inside the outer ring (and the holes apart), a point x
// is free of -A + int(P) iff x - int(P), convex and open, misses -A: iff it lies in the open
// outside of -filled or in one open hole -int(H) (disjoint open sets: a connected set in their
// union lies in one), and x - int(P) lies in -int(H) iff x - P lies in -H (docs/theory.md,
// "Objects with convex holes").
std::optional<std::vector<BoundarySegment>> holed_sum(const HoledBody& body, const RobotDisc& disc,
                                                      const Deadline& deadline) {
  const Ring p = disc_for(disc, nullptr);
  const ConvexPiece pk = to_kernel(p);
  std::vector<ConvexPiece> sums;
  for (const Ring& piece : body.filled_pieces)
    sums.push_back(convex_sum(to_kernel(reflected(piece)), pk));
  std::vector<BoundarySegment> out = union_of_pieces(sums, deadline);
  for (const Ring& h : body.holes) {
    const std::optional<Ring> inside = swept_inside(reflected(h), p);
    if (!inside) return std::nullopt;
    if (!inside->empty()) append_hole_boundary(*inside, out);
  }
  return out;
}

std::optional<HoledTurning> holed_turning(const HoledBody& body, const ExactRotation& spread,
                                          bool outer) {
  HoledTurning out;
  if (!outer) {
    for (const Ring& piece : body.filled_pieces) {
      const std::optional<Ring> hull = swept_hull(piece, spread);
      if (!hull) return std::nullopt;  // not for a spread the arcs use (rotation_core.hpp)
      out.pieces.push_back(*hull);
    }
    for (const Ring& h : body.holes) {
      const std::optional<Ring> core = rotation_core(h, spread);
      out.holes.push_back(core && core->size() >= 3 ? *core : Ring{});
    }
    return out;
  }
  for (const Ring& piece : body.filled_pieces) {
    const std::optional<Ring> core = rotation_core(piece, spread);
    out.pieces.push_back(core && core->size() >= 3 ? *core : Ring{});
  }
  // Each hole's swept hull inside exactly one core, strictly, and strictly apart from the other
  // cores and hulls: then every piece's set below is a convex region with convex holes strictly
  // inside it, and a convex part of x - int(P_L) that meets core(L) only inside hulls lies in one.
  for (const Ring& h : body.holes) {
    const std::optional<Ring> hull = swept_hull(h, spread);
    if (!hull) return std::nullopt;
    std::optional<std::size_t> in;
    for (std::size_t j = 0; j < out.pieces.size(); ++j) {
      if (out.pieces[j].empty()) continue;
      if (convex_strictly_inside(*hull, out.pieces[j])) {
        if (in) return std::nullopt;
        in = j;
      } else if (!convex_strictly_apart(*hull, out.pieces[j])) {
        return std::nullopt;
      }
    }
    if (!in) return std::nullopt;
    for (const Ring& other : out.holes) {
      if (!convex_strictly_apart(*hull, other)) return std::nullopt;
    }
    out.holes.push_back(*hull);
    out.home.push_back(*in);
  }
  return out;
}

std::optional<std::vector<std::vector<BoundarySegment>>> holed_cores(const HoledTurning& outer,
                                                                     const RobotDisc& disc) {
  std::vector<std::vector<BoundarySegment>> regions;
  for (std::size_t j = 0; j < outer.pieces.size(); ++j) {
    const Ring& core = outer.pieces[j];
    if (core.empty()) continue;
    const Ring p = disc_for(disc, &core);
    std::vector<BoundarySegment> region =
        piece_boundary(convex_sum(to_kernel(reflected(core)), to_kernel(p)));
    for (std::size_t k = 0; k < outer.holes.size(); ++k) {
      if (outer.home[k] != j) continue;
      const std::optional<Ring> inside = swept_inside(reflected(outer.holes[k]), p);
      if (!inside) return std::nullopt;
      if (!inside->empty()) append_hole_boundary(*inside, region);
    }
    regions.push_back(std::move(region));
  }
  return regions;
}

std::vector<BoundarySegment> holed_swept(const HoledTurning& inner, const RobotDisc& disc,
                                         const Deadline& deadline) {
  std::vector<ConvexPiece> sums;
  for (const Ring& hull : inner.pieces)
    sums.push_back(convex_sum(to_kernel(reflected(hull)), to_kernel(disc_for(disc, &hull))));
  std::vector<BoundarySegment> out = union_of_pieces(sums, deadline);
  const Ring p = disc_for(disc, nullptr);
  for (const Ring& core : inner.holes) {
    if (core.empty()) continue;
    const std::optional<Ring> inside = swept_inside(reflected(core), p);
    if (inside && !inside->empty()) append_hole_boundary(*inside, out);
  }
  return out;
}

}  // namespace cagecheck::detail
