#include "slice/rounded_shape.hpp"

#include "geometry/interval_filter.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace cagecheck::detail {
namespace {

struct Box {
  double x0, x1, y0, y1;
};

struct LessXY {
  bool operator()(const KPoint& a, const KPoint& b) const {
    return CGAL::compare_xy(a, b) == CGAL::SMALLER;
  }
};

// Orientation of c against the line a -> b: +1, -1, or 0 when uncertain or collinear.
int certain_side(const IntervalPoint& a, const IntervalPoint& b, const IntervalPoint& c) {
  const Interval o = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  if (CGAL::certainly(o > 0)) return 1;
  if (CGAL::certainly(o < 0)) return -1;
  return 0;
}

}  // namespace

RoundedShape::RoundedShape(const std::vector<BoundarySegment>& exact, double margin)
    : margin_(margin) {
  std::map<KPoint, std::size_t, LessXY> index;
  std::vector<IntervalPoint> at;
  auto vertex = [&](const KPoint& p) {
    const auto [it, fresh] = index.emplace(p, at.size());
    if (fresh) {
      // Exact first: a lazy number's enclosure is only tight once its exact value is known.
      const Rational x(p.x().exact()), y(p.y().exact());
      at.push_back(IntervalPoint{to_interval(x), to_interval(y)});
    }
    return it->second;
  };
  for (const BoundarySegment& s : exact)
    edges_.push_back(Edge{vertex(s.source), vertex(s.target), s.left, s.right});
  for (const IntervalPoint& p : at) {
    x_lo_.push_back(p.x.inf());
    x_hi_.push_back(p.x.sup());
    y_lo_.push_back(p.y.inf());
    y_hi_.push_back(p.y.sup());
  }
  // Feature pairs closer than 4 margin (placements move each vertex by at most margin / sqrt(2),
  // so two features approach by less than 1.5 margin): only pairs whose boxes, grown by that
  // much, overlap can be, so a sweep over x finds them.
  const double apart = 4 * margin;
  const Interval apart_squared = Interval(apart) * Interval(apart);
  auto far = [&](const Interval& squared) { return squared.inf() > apart_squared.sup(); };
  std::vector<Box> boxes;
  for (const Edge& e : edges_) {
    boxes.push_back(Box{std::min(x_lo_[e.source], x_lo_[e.target]) - apart,
                        std::max(x_hi_[e.source], x_hi_[e.target]) + apart,
                        std::min(y_lo_[e.source], y_lo_[e.target]) - apart,
                        std::max(y_hi_[e.source], y_hi_[e.target]) + apart});
  }
  std::vector<std::size_t> by_x(edges_.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].x0 < boxes[b].x0; });
  auto point_far_from = [&](std::size_t v, const Edge& e) {
    return far(squared_distance_to_segment(at[v], at[e.source], at[e.target]));
  };
  auto pair_apart = [&](const Edge& a, const Edge& b) {
    const bool ss = a.source == b.source, st = a.source == b.target, ts = a.target == b.source,
               tt = a.target == b.target;
    const int shared = ss + st + ts + tt;
    if (shared > 1) return false;  // the same segment twice, or a two-segment loop
    if (shared == 1) {
      const std::size_t a_other = (ss || st) ? a.target : a.source;
      const std::size_t b_other = (ss || ts) ? b.target : b.source;
      return point_far_from(a_other, b) && point_far_from(b_other, a);
    }
    if (!(point_far_from(a.source, b) && point_far_from(a.target, b) &&
          point_far_from(b.source, a) && point_far_from(b.target, a))) {
      return false;
    }
    // Far endpoints bound the distance of disjoint segments; disjointness must be certain.
    const int s1 = certain_side(at[a.source], at[a.target], at[b.source]);
    const int s2 = certain_side(at[a.source], at[a.target], at[b.target]);
    if (s1 != 0 && s1 == s2) return true;
    const int s3 = certain_side(at[b.source], at[b.target], at[a.source]);
    const int s4 = certain_side(at[b.source], at[b.target], at[a.target]);
    return s3 != 0 && s3 == s4;
  };
  for (const Edge& e : edges_) {
    const Interval dx = at[e.target].x - at[e.source].x, dy = at[e.target].y - at[e.source].y;
    if (e.source == e.target || !far(dx * dx + dy * dy)) return;  // a segment that could collapse
  }
  for (std::size_t i = 0; i < by_x.size(); ++i) {
    const Box& bi = boxes[by_x[i]];
    for (std::size_t j = i + 1; j < by_x.size() && boxes[by_x[j]].x0 <= bi.x1; ++j) {
      const Box& bj = boxes[by_x[j]];
      if (bj.y1 < bi.y0 || bi.y1 < bj.y0) continue;
      if (!pair_apart(edges_[by_x[i]], edges_[by_x[j]])) return;
    }
  }
  movable_ = true;
}

std::optional<std::vector<BoundarySegment>> RoundedShape::placed(const ExactRotation& rotation,
                                                                 const Point2& center) const {
  if (!movable_) return std::nullopt;
  const Interval c0 = to_interval(rotation.cos), s0 = to_interval(rotation.sin);
  const IntervalPoint t0 = to_interval(center);
  // The vertices' new places as doubles, under one rounding-mode switch for the whole loop
  // (the protected interval type switches for every operation: most of this function's time).
  std::vector<double> at(2 * x_lo_.size());
  {
    using Fast = CGAL::Interval_nt<false>;  // valid only while rounding is set upward
    const CGAL::Protect_FPU_rounding<true> upward;
    const Fast c(c0.inf(), c0.sup()), s(s0.inf(), s0.sup());
    const Fast tx(t0.x.inf(), t0.x.sup()), ty(t0.y.inf(), t0.y.sup());
    const double allowed = 0.5 * margin_;
    for (std::size_t i = 0; i < x_lo_.size(); ++i) {
      const Fast x(x_lo_[i], x_hi_[i]), y(y_lo_[i], y_hi_[i]);
      // Encloses the exact R v + t; any double inside is within the enclosure's width of it.
      const Fast px = c * x - s * y + tx;
      const Fast py = s * x + c * y + ty;
      // Widths rounded upward: a width accepted here is at most the allowed one.
      if (!(px.sup() - px.inf() <= allowed && py.sup() - py.inf() <= allowed)) return std::nullopt;
      // Any double in the enclosure will do; the clamp keeps the (upward-rounded) middle in it.
      at[2 * i] = std::clamp(px.inf() + 0.5 * (px.sup() - px.inf()), px.inf(), px.sup());
      at[2 * i + 1] = std::clamp(py.inf() + 0.5 * (py.sup() - py.inf()), py.inf(), py.sup());
    }
  }
  std::vector<KPoint> moved;
  moved.reserve(x_lo_.size());
  for (std::size_t i = 0; i < x_lo_.size(); ++i) moved.emplace_back(at[2 * i], at[2 * i + 1]);
  std::vector<BoundarySegment> out;
  out.reserve(edges_.size());
  for (const Edge& e : edges_)
    out.push_back(BoundarySegment{moved[e.source], moved[e.target], e.left, e.right});
  return out;
}

}  // namespace cagecheck::detail
