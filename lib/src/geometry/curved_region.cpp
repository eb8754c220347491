// Inner and outer polygons of a region bounded by lines, Bezier curves and elliptical arcs
// (docs/theory.md, "Curved outlines"): the chord polygon of the subdivided curves, without
// (inner) and with (outer) the pieces' hulls, each curve piece lying in its hull.
#include <cagecheck/geometry/curved_region.hpp>

#include "geometry/cgal_kernel.hpp"
#include "geometry/elliptical_arc.hpp"
#include "geometry/ring_geometry.hpp"

#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>

#include <iterator>

namespace cagecheck {
namespace {

using detail::Kernel;
using detail::KPoint;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using KPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using detail::FlatPiece;

Point2 midpoint(const Point2& a, const Point2& b) {
  return Point2{(a.x + b.x) / 2, (a.y + b.y) / 2};
}

// The two halves of a Bezier segment at t = 1/2 (de Casteljau): exact, and together the same
// curve.
std::pair<CurveSegment, CurveSegment> halves(const CurveSegment& s) {
  std::vector<Point2> level = s.control;
  CurveSegment left, right;
  left.control.push_back(level.front());
  right.control.push_back(level.back());
  while (level.size() > 1) {
    std::vector<Point2> next;
    for (std::size_t i = 0; i + 1 < level.size(); ++i)
      next.push_back(midpoint(level[i], level[i + 1]));
    level = std::move(next);
    left.control.push_back(level.front());
    right.control.push_back(level.back());
  }
  std::reverse(right.control.begin(), right.control.end());
  return {left, right};
}

// Every control point within sqrt(limit) of the chord: the hull, which holds the piece, lies
// within that distance of the chord.
bool flat_enough(const CurveSegment& s, const Rational& squared_limit) {
  for (std::size_t i = 1; i + 1 < s.control.size(); ++i) {
    if (geom::squared_distance_to_segment(s.control[i], s.control.front(), s.control.back()) >
        squared_limit)
      return false;
  }
  return true;
}

// A Bezier curve's (or line's) pieces, each flat enough, in order; false when there would be
// more than `room` in `out`.
bool subdivide_bezier(const CurveSegment& s, const Rational& squared_limit, std::size_t room,
                      std::vector<FlatPiece>& out) {
  std::vector<CurveSegment> stack{s};  // last out first: left halves before right ones
  while (!stack.empty()) {
    CurveSegment piece = std::move(stack.back());
    stack.pop_back();
    if (piece.control.size() <= 2 || flat_enough(piece, squared_limit)) {
      if (out.size() >= room) return false;
      const Point2 start = piece.control.front();
      out.push_back(FlatPiece{
          start, piece.control.size() > 2 ? std::move(piece.control) : std::vector<Point2>{}});
      continue;
    }
    auto [left, right] = halves(piece);
    stack.push_back(std::move(right));
    stack.push_back(std::move(left));
  }
  return true;
}

// Why a curve could not be cut into pieces within the limit (empty: it was).
struct CutProblem {
  bool too_many = false;
  std::string message;
};

// A run of straight segments (its vertices, in order, the last one's end included) as pieces:
// from each piece's start, as many segments as keep every vertex between within the limit of
// the chord. A polyline lies in the convex hull of its vertices, so the run's pieces are pieces
// as the Bezier curves' are (docs/theory.md, "Curved outlines": straight runs).
bool merge_straight_run(const std::vector<Point2>& run, const Rational& squared_limit,
                        std::size_t room, std::vector<FlatPiece>& out) {
  constexpr std::size_t kLongestPiece = 64;  // segments in one piece: bounds the checks' work
  std::size_t i = 0;
  while (i + 1 < run.size()) {
    std::size_t j = i + 1;  // the piece ends at run[j]
    while (j + 1 < run.size() && j + 1 - i <= kLongestPiece) {
      bool flat = true;
      for (std::size_t k = i + 1; k <= j && flat; ++k)
        flat = geom::squared_distance_to_segment(run[k], run[i], run[j + 1]) <= squared_limit;
      if (!flat) break;
      ++j;
    }
    if (out.size() >= room) return false;
    std::vector<Point2> hull;
    if (j > i + 1)
      hull.assign(run.begin() + static_cast<std::ptrdiff_t>(i),
                  run.begin() + static_cast<std::ptrdiff_t>(j) + 1);
    out.push_back(FlatPiece{run[i], std::move(hull)});
    i = j;
  }
  return true;
}

// A curve's pieces, each within `limit` of its chord, in order.
std::optional<CutProblem> subdivide(const ClosedCurve& curve, const Rational& limit,
                                    std::size_t room, std::vector<FlatPiece>& out) {
  const Rational squared_limit = limit * limit;
  std::vector<Point2> run;  // the straight segments met since the last curve
  const auto flush = [&]() {
    const bool fits = run.size() < 2 || merge_straight_run(run, squared_limit, room, out);
    run.clear();
    return fits;
  };
  for (const CurveSegment& s : curve.segments) {
    if (s.control.size() == 2 && !s.arc) {
      if (run.empty()) run.push_back(s.control.front());
      run.push_back(s.control.back());
      continue;
    }
    if (!flush()) return CutProblem{true, ""};
    if (!s.arc) {
      if (!subdivide_bezier(s, squared_limit, room, out)) return CutProblem{true, ""};
      continue;
    }
    auto pieces = detail::arc_pieces(s.control.front(), s.control.back(), *s.arc, limit,
                                     room - std::min(room, out.size()));
    if (auto* p = std::get_if<detail::ArcPiecesProblem>(&pieces))
      return p->too_many ? CutProblem{true, ""} : CutProblem{false, p->message};
    auto& cut = std::get<std::vector<FlatPiece>>(pieces);
    out.insert(out.end(), std::make_move_iterator(cut.begin()), std::make_move_iterator(cut.end()));
  }
  if (!flush()) return CutProblem{true, ""};
  return std::nullopt;
}

Polygon kernel_polygon(const Ring& ring) {
  Polygon p;
  for (const Point2& v : ring) p.push_back(detail::to_kernel(v));
  return p;
}

// The convex hull of a piece's hull points, when it has an interior (a straight piece, or a
// flat Bezier curve lying on its chord, adds nothing to either polygon).
std::optional<Polygon> hull_of(const FlatPiece& piece) {
  if (piece.hull.size() <= 2) return std::nullopt;
  std::vector<KPoint> points, hull;
  for (const Point2& p : piece.hull) points.push_back(detail::to_kernel(p));
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  if (hull.size() < 3) return std::nullopt;
  return Polygon(hull.begin(), hull.end());  // counter-clockwise
}

// The ring without vertices on the line of their neighbours.
Ring without_collinear(Ring ring) {
  bool changed = true;
  while (changed && ring.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() > 3; ++i) {
      const Point2& a = ring[(i + ring.size() - 1) % ring.size()];
      const Point2& c = ring[(i + 1) % ring.size()];
      if (geom::orientation(a, ring[i], c) == 0) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  return ring;
}

Ring to_ring(const Polygon& p) {
  Ring out;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) out.push_back(detail::to_point(*v));
  return without_collinear(geom::without_repeated_vertices(out));
}

// The one polygon with holes of a set, as the scene reader would accept it (simple rings, holes
// inside the outer ring and apart from it and from each other), or nothing.
std::optional<PolygonWithHoles> single_polygon(const PolygonSet& set) {
  if (set.number_of_polygons_with_holes() != 1) return std::nullopt;
  std::vector<KPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  if (parts.front().is_unbounded()) return std::nullopt;
  PolygonWithHoles out;
  out.outer = geom::oriented(to_ring(parts.front().outer_boundary()), true);
  if (geom::ring_defect(out.outer)) return std::nullopt;
  for (auto h = parts.front().holes_begin(); h != parts.front().holes_end(); ++h) {
    Ring hole = geom::oriented(to_ring(*h), false);
    if (geom::ring_defect(hole) || geom::rings_touch(hole, out.outer)) return std::nullopt;
    for (const Ring& other : out.holes)
      if (geom::rings_touch(hole, other)) return std::nullopt;
    out.holes.push_back(std::move(hole));
  }
  return out;
}

// One attempt at a given flatness: nothing when a chord ring is not simple or a polygon is not
// one simple polygon with holes (finer pieces may mend either), or when the curves could not
// be cut (`problem` says why).
std::optional<RegionBounds> bounds_at(const CurvedRegion& region, const Rational& limit,
                                      std::size_t max_pieces, CutProblem& problem) {
  PolygonSet chords;  // even-odd over the chord rings
  std::vector<Polygon> hulls;
  std::vector<bool> counter_clockwise;
  std::size_t pieces = 0;
  for (const ClosedCurve& curve : region.curves) {
    std::vector<FlatPiece> parts;
    if (auto p = subdivide(curve, limit, max_pieces - pieces, parts)) {
      problem = *p;
      return std::nullopt;
    }
    pieces += parts.size();
    Ring ring;
    for (const FlatPiece& p : parts) ring.push_back(p.start);
    ring = geom::without_repeated_vertices(ring);
    if (geom::ring_defect(ring)) return std::nullopt;
    counter_clockwise.push_back(geom::twice_signed_area(ring) > 0);
    chords.symmetric_difference(kernel_polygon(geom::oriented(ring, true)));
    for (const FlatPiece& p : parts)
      if (auto h = hull_of(p)) hulls.push_back(std::move(*h));
  }
  PolygonSet covered;
  if (!hulls.empty()) covered.join(hulls.begin(), hulls.end());
  PolygonSet inner = chords, outer = chords;
  inner.difference(covered);
  outer.join(covered);
  auto in = single_polygon(inner);
  auto out = single_polygon(outer);
  if (!in || !out) return std::nullopt;
  return RegionBounds{std::move(*in), std::move(*out), pieces, std::move(counter_clockwise)};
}

}  // namespace

std::optional<bool> nonzero_fill_is_even_odd(const CurvedRegion& region) {
  if (region.curves.size() <= 1) return true;
  const geom::BoundingBox box = geom::bounding_box(enclosing_points(region));
  const Rational size = std::max(box.width(), box.height());
  // Each curve alone: its polygons and its direction (that of its chord ring, which winds about
  // the points of its inner polygon as the curve does: the lemma of docs/theory.md).
  for (Rational tolerance = size / 100; tolerance >= size / 100000; tolerance /= 10) {
    std::vector<RegionBounds> alone;
    for (const ClosedCurve& c : region.curves) {
      auto b = region_bounds(CurvedRegion{{c}}, tolerance);
      if (!std::holds_alternative<RegionBounds>(b)) return std::nullopt;
      alone.push_back(std::get<RegionBounds>(b));
    }
    // inside[j][i]: curve j lies in curve i (the curves do not cross, so one point says it).
    const std::size_t n = region.curves.size();
    std::vector<std::vector<bool>> inside(n, std::vector<bool>(n, false));
    bool decided = true;
    for (std::size_t j = 0; j < n && decided; ++j) {
      const Point2 p = region.curves[j].segments.front().control.front();
      for (std::size_t i = 0; i < n && decided; ++i) {
        if (i == j) continue;
        if (geom::side_of_polygon(p, alone[i].inner) == geom::Side::Inside) {
          inside[j][i] = true;
        } else if (geom::side_of_polygon(p, alone[i].outer) != geom::Side::Outside) {
          decided = false;  // within the tolerance of curve i: finer polygons
        }
      }
    }
    if (!decided) continue;
    // The curve a curve lies directly in is the one holding it that the most others hold.
    for (std::size_t j = 0; j < n; ++j) {
      std::optional<std::size_t> parent;
      std::size_t depth = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (!inside[j][i]) continue;
        const auto d =
            static_cast<std::size_t>(std::count(inside[i].begin(), inside[i].end(), true));
        if (!parent || d > depth) parent = i, depth = d;
      }
      if (parent && alone[j].counter_clockwise[0] == alone[*parent].counter_clockwise[0])
        return false;
    }
    return true;
  }
  return std::nullopt;
}

Point2 point_at(const CurveSegment& segment, const Rational& t) {
  std::vector<Point2> level = segment.control;
  const Rational s = 1 - t;
  while (level.size() > 1) {
    std::vector<Point2> next;
    for (std::size_t i = 0; i + 1 < level.size(); ++i)
      next.push_back(
          Point2{s * level[i].x + t * level[i + 1].x, s * level[i].y + t * level[i + 1].y});
    level = std::move(next);
  }
  return level.front();
}

std::variant<RegionBounds, RegionBoundsProblem> region_bounds(const CurvedRegion& region,
                                                              const Rational& tolerance,
                                                              std::size_t max_pieces) {
  if (tolerance <= 0) return RegionBoundsProblem{"the flattening tolerance must be positive"};
  if (region.curves.empty()) return RegionBoundsProblem{"the region has no boundary"};
  // Control points within tolerance / 2 of the chord: the hull lies within tolerance / 2 of the
  // chord, the chord within tolerance / 2 of the curve, so each polygon within the tolerance of
  // it. Where a polygon is not one simple polygon, halve the limit (coarse chords of a thin part
  // may cross or pinch) while the pieces allow.
  Rational limit = tolerance / 2;
  for (int attempt = 0; attempt < 16; ++attempt) {
    CutProblem problem;
    if (auto b = bounds_at(region, limit, max_pieces, problem)) return *b;
    if (!problem.message.empty()) return RegionBoundsProblem{problem.message};
    if (problem.too_many) break;
    limit /= 2;
  }
  return RegionBoundsProblem{
      "no inner and outer polygon within the tolerance: the curves cross or touch, or a part "
      "of the region is too thin for the pieces allowed"};
}

}  // namespace cagecheck
