#include "slice/window_clip.hpp"

#include <algorithm>
#include <array>

namespace cagecheck::detail {
namespace {

// The box's corners and edges counter-clockwise: bottom, right, top, left. Edge k runs from
// corner k to corner k + 1 with the box's inside on its left.
enum Edge { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

bool on_box_line(const KPoint& p, const Window& w) {
  return p.x() == w.lo.x() || p.x() == w.hi.x() || p.y() == w.lo.y() || p.y() == w.hi.y();
}

// Cover count at p (on no segment) by a ray towards +x, coming in from infinity (count 0):
// crossing a segment from its right to its left side adds the regions on its left and removes
// those on its right. An upward segment has +x on its right; a downward one on its left.
// Half-open in y, so a ray through a vertex counts each crossing once.
std::optional<int> cover_at(const KPoint& p, const std::vector<BoundarySegment>& segments) {
  int count = 0;
  const auto py = p.approx().y();
  for (const BoundarySegment& s : segments) {
    const KPoint& a = s.source;
    const KPoint& b = s.target;
    // Both ends certainly above or below p: the ray misses it (the enclosures need no lazy
    // number, whose every coordinate read is a construction).
    const auto ay = a.approx().y(), by = b.approx().y();
    if ((ay.inf() > py.sup() && by.inf() > py.sup()) ||
        (ay.sup() < py.inf() && by.sup() < py.inf())) {
      continue;
    }
    const bool up = a.y() <= p.y() && p.y() < b.y();
    const bool down = b.y() <= p.y() && p.y() < a.y();
    if (!up && !down) continue;
    const CGAL::Orientation o = CGAL::orientation(a, b, p);
    if (o == CGAL::COLLINEAR) return std::nullopt;  // p on the segment: not expected here
    const bool crossing_beyond_p = up ? o == CGAL::LEFT_TURN : o == CGAL::RIGHT_TURN;
    if (crossing_beyond_p) count += up ? s.left - s.right : s.right - s.left;
  }
  return count;
}

// The part of s inside the closed box (Liang-Barsky in exact arithmetic): parameters t0 < t1 of
// a + t (b - a), each with the box edge it was cut at (-1: not cut), or nothing when no stretch
// of positive length is inside.
struct InsidePart {
  FT t0 = 0, t1 = 1;
  int edge0 = -1, edge1 = -1;
};

std::optional<InsidePart> inside_part(const BoundarySegment& s, const Window& w) {
  const KPoint& a = s.source;
  const FT dx = s.target.x() - a.x();
  const FT dy = s.target.y() - a.y();
  InsidePart part;
  // Edge `edge`'s side: p t <= q.
  auto keep = [&](const FT& p, const FT& q, int edge) {
    if (p == 0) return q >= 0;
    const FT r = q / p;
    if (p < 0) {
      if (r > part.t0) {
        part.t0 = r;
        part.edge0 = edge;
      }
    } else if (r < part.t1) {
      part.t1 = r;
      part.edge1 = edge;
    }
    return true;
  };
  if (!keep(-dx, a.x() - w.lo.x(), kLeft) || !keep(dx, w.hi.x() - a.x(), kRight) ||
      !keep(-dy, a.y() - w.lo.y(), kBottom) || !keep(dy, w.hi.y() - a.y(), kTop)) {
    return std::nullopt;
  }
  if (!(part.t0 < part.t1)) return std::nullopt;
  return part;
}

// The point of s at parameter t, cut at box edge `edge`: its coordinate across that edge is the
// box's own number (the same exact value, not one computed to equal it: the arrangement then
// compares them without falling back to exact arithmetic).
KPoint cut_point(const BoundarySegment& s, const FT& t, int edge, const Window& w) {
  const KPoint& a = s.source;
  switch (edge) {
    case kLeft:
      return KPoint(w.lo.x(), a.y() + t * (s.target.y() - a.y()));
    case kRight:
      return KPoint(w.hi.x(), a.y() + t * (s.target.y() - a.y()));
    case kBottom:
      return KPoint(a.x() + t * (s.target.x() - a.x()), w.lo.y());
    default:
      return KPoint(a.x() + t * (s.target.x() - a.x()), w.hi.y());
  }
}

// A crossing of a box edge: the point, and how the cover count changes there when walking the
// box's boundary counter-clockwise.
struct Crossing {
  KPoint point;
  int change;
};
using Crossings = std::array<std::vector<Crossing>, 4>;

// Walking edge k (direction e) across a segment of direction d goes from its right to its left
// iff cross(d, e) > 0, entering the regions on its left and leaving those on its right.
int change_at(const BoundarySegment& s, int edge) {
  const FT dx = s.target.x() - s.source.x(), dy = s.target.y() - s.source.y();
  bool to_left = false;
  switch (edge) {
    case kBottom:
      to_left = dy < 0;
      break;
    case kRight:
      to_left = dx > 0;
      break;
    case kTop:
      to_left = dy > 0;
      break;
    default:
      to_left = dx < 0;
      break;
  }
  return to_left ? s.left - s.right : s.right - s.left;
}

std::array<KPoint, 4> corners_of(const Window& w) {
  return {KPoint(w.lo.x(), w.lo.y()), KPoint(w.hi.x(), w.lo.y()), KPoint(w.hi.x(), w.hi.y()),
          KPoint(w.lo.x(), w.hi.y())};
}

// The parts of the segments inside the box into `out`, their cuts into `crossings`; false when
// the shape is degenerate for the clip (an end on a box line, a corner on a segment).
bool clip_segments(const std::vector<BoundarySegment>& segments, const Window& w,
                   std::vector<BoundarySegment>& out, Crossings& crossings) {
  const std::array<KPoint, 4> corners = corners_of(w);
  // Interval bounds of the box settle most segments without exact arithmetic: those strictly
  // outside (dropped) and strictly inside (kept as they are).
  const auto xlo = CGAL::to_interval(w.lo.x()), xhi = CGAL::to_interval(w.hi.x());
  const auto ylo = CGAL::to_interval(w.lo.y()), yhi = CGAL::to_interval(w.hi.y());
  for (const BoundarySegment& s : segments) {
    // The points' own enclosures (reading a lazy point's coordinate constructs a number).
    const auto& pa = s.source.approx();
    const auto& pb = s.target.approx();
    const double x_min = std::min(pa.x().inf(), pb.x().inf());
    const double x_max = std::max(pa.x().sup(), pb.x().sup());
    const double y_min = std::min(pa.y().inf(), pb.y().inf());
    const double y_max = std::max(pa.y().sup(), pb.y().sup());
    if (x_max < xlo.first || x_min > xhi.second || y_max < ylo.first || y_min > yhi.second)
      continue;
    if (x_min > xlo.second && x_max < xhi.first && y_min > ylo.second && y_max < yhi.first) {
      out.push_back(s);
      continue;
    }
    const KPoint& a = s.source;
    const KPoint& b = s.target;
    if (on_box_line(a, w) || on_box_line(b, w)) return false;
    for (const KPoint& c : corners) {
      if (CGAL::orientation(a, b, c) == CGAL::COLLINEAR &&
          CGAL::collinear_are_ordered_along_line(a, c, b)) {
        return false;
      }
    }
    const auto part = inside_part(s, w);
    if (!part) continue;
    const KPoint from = part->edge0 < 0 ? a : cut_point(s, part->t0, part->edge0, w);
    const KPoint to = part->edge1 < 0 ? b : cut_point(s, part->t1, part->edge1, w);
    out.push_back(BoundarySegment{from, to, s.left, s.right});
    // With no end on a box line and no corner on the segment, a cut end is a transversal
    // crossing of one edge's interior (the segment is not parallel to that edge).
    if (part->edge0 >= 0)
      crossings[static_cast<std::size_t>(part->edge0)].push_back({from, change_at(s, part->edge0)});
    if (part->edge1 >= 0)
      crossings[static_cast<std::size_t>(part->edge1)].push_back({to, change_at(s, part->edge1)});
  }
  return true;
}

// The box's edges, split at the crossings, counter-clockwise from the first corner: the count
// there by one exact ray count (no segment passes through a corner), then updated at each
// crossing. Each stretch with a positive count bounds the clipped regions on the box's side.
// False when the labels are inconsistent (a negative count, or a walk that does not close).
bool add_box_edges(const std::vector<BoundarySegment>& segments, const Window& w,
                   Crossings& crossings, std::vector<BoundarySegment>& out) {
  const std::array<KPoint, 4> corners = corners_of(w);
  const std::optional<int> start = cover_at(corners[0], segments);
  if (!start) return false;
  int count = *start;
  for (int k = 0; k < 4; ++k) {
    std::vector<Crossing>& points = crossings[static_cast<std::size_t>(k)];
    auto along = [k](const Crossing& u, const Crossing& v) {
      switch (k) {
        case kBottom:
          return u.point.x() < v.point.x();
        case kRight:
          return u.point.y() < v.point.y();
        case kTop:
          return u.point.x() > v.point.x();
        default:
          return u.point.y() > v.point.y();
      }
    };
    std::sort(points.begin(), points.end(), along);
    KPoint from = corners[static_cast<std::size_t>(k)];
    for (std::size_t i = 0; i <= points.size(); ++i) {
      const KPoint to =
          i < points.size() ? points[i].point : corners[static_cast<std::size_t>((k + 1) % 4)];
      if (count < 0) return false;
      if (count > 0 && from != to) out.push_back(BoundarySegment{from, to, count, 0});
      if (i < points.size()) count += points[i].change;
      from = to;
    }
  }
  return count == *start;
}

}  // namespace

std::optional<std::vector<BoundarySegment>> clipped_to_window(
    const std::vector<BoundarySegment>& segments, const Window& w) {
  std::vector<BoundarySegment> out;
  Crossings crossings;
  if (!clip_segments(segments, w, out, crossings)) return std::nullopt;
  // No segment dropped and none cut: with no end on a box line, every one lies inside the box,
  // so the box's boundary meets none and lies beyond them all, in the unbounded face, covered by
  // none of the (bounded) regions: no box edge bounds anything, and the shape is its own clip.
  const bool cut = std::any_of(crossings.begin(), crossings.end(),
                               [](const std::vector<Crossing>& c) { return !c.empty(); });
  if (!cut && out.size() == segments.size()) return out;
  // Inconsistent labels: leave the shape whole.
  if (!add_box_edges(segments, w, crossings, out)) return std::nullopt;
  return out;
}

}  // namespace cagecheck::detail
