// The paper's decentralized test (docs/theory.md, "The paper's decentralized test"). A + (-A) is
// built once per object as the union of convex sums of its triangles (cannot lose holes); each pair
// test is then a point-to- set distance at one exact rotation: C-obstacles of robots i and j (open)
// intersect at R iff c_j - c_i is in R(A + (-A)) + int D(r_i + r_j), iff dist(R^T (c_j - c_i), A +
// (-A)) < r_i + r_j.
#include <cagecheck/decentral/decentralized.hpp>

#include "geometry/convex_pieces.hpp"
#include "geometry/interval_filter.hpp"
#include "geometry/ring_geometry.hpp"
#include "slice/cover_arrangement.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace cagecheck {

struct NeighbourPairTest::Impl {
  DecentralOptions options;
  PolygonWithHoles body;  // the object in its body frame
  Point2 reference;
  std::unique_ptr<detail::CoverArrangement> difference;  // A + (-A), as a covered region
  std::vector<std::pair<Point2, Point2>> boundary;       // its boundary, exact
  Rational min_width_squared;                            // w^2: squared distance 0 -> boundary
  std::vector<ExactRotation> samples;
  std::vector<std::pair<detail::Interval, detail::Interval>> sample_intervals;  // cos, sin
  detail::IntervalRegion region;  // the boundary of A + (-A), for the filter

  // Whether the pair is closed at sample k: u = R^T d within reach of A + (-A). The filter
  // decides when its enclosures are clear: a boundary point nearer than the reach proves it
  // closed (the closure of the set is nearer still); a boundary farther than the reach leaves
  // inside (closed) or outside (open), told by crossing parity. Otherwise rationals decide.
  bool closed_at(std::size_t k, const Point2& d, const detail::IntervalPoint& di,
                 const Rational& reach_squared, const detail::Interval& reach_squared_i) const {
    const ExactRotation& r = samples[k];
    if (options.interval_filter) {
      const auto& [c, s] = sample_intervals[k];
      const detail::IntervalPoint u{c * di.x + s * di.y, c * di.y - s * di.x};
      if (const std::optional<bool> near = detail::nearer_than(u, region, reach_squared_i)) {
        if (*near) return true;
        if (const std::optional<bool> covered = detail::covered_by_parity(u, region))
          return *covered;
      }
    }
    // R^T d, exact: R is orthogonal and rational.
    const Point2 u{r.cos * d.x + r.sin * d.y, -r.sin * d.x + r.cos * d.y};
    return squared_distance_to_difference(u) < reach_squared;
  }

  Rational squared_distance_to_difference(const Point2& u) const {
    if (difference->in_covered_closure(detail::to_kernel(u))) return Rational(0);
    Rational best = -1;
    for (const auto& [a, b] : boundary) {
      const Rational d = geom::squared_distance_to_segment(u, a, b);
      if (best < 0 || d < best) best = d;
    }
    return best;
  }

  // |d| < r + w exactly, with w = sqrt(min_width_squared): |d|^2 - r^2 - w^2 < 2 r w.
  bool within_gap_rule(const Point2& d, const Rational& r) const {
    const Rational lhs = d.x * d.x + d.y * d.y - r * r - min_width_squared;
    if (lhs < 0) return true;
    return lhs * lhs < 4 * r * r * min_width_squared;
  }
};

NeighbourPairTest::NeighbourPairTest(const Scene& scene, const DecentralOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.body = geom::body_frame(scene.object, scene.reference);
  m.reference = scene.reference;
  const std::vector<Ring> convex = detail::merged_convex(detail::triangulate(m.body));
  std::vector<detail::BoundarySegment> segments;
  for (const Ring& a : convex) {
    const detail::ConvexPiece pa = detail::to_kernel(a);
    for (const Ring& b : convex) {
      detail::ConvexPiece minus_b;
      for (const Point2& p : b) minus_b.push_back(detail::to_kernel(Point2{-p.x, -p.y}));
      detail::append_piece_boundary(detail::convex_sum(pa, minus_b), segments);
    }
  }
  const detail::CoverArrangement pieces(segments);
  const auto outline = pieces.union_boundary();
  m.difference = std::make_unique<detail::CoverArrangement>(outline);
  for (const auto& s : outline) {
    m.boundary.emplace_back(detail::to_point(s.source), detail::to_point(s.target));
    const std::pair<detail::IntervalPoint, detail::IntervalPoint> edge{
        detail::to_interval(m.boundary.back().first),
        detail::to_interval(m.boundary.back().second)};
    m.region.edges.push_back(edge);
    if (s.left != s.right) m.region.separating.push_back(edge);
  }
  m.min_width_squared = -1;
  for (const auto& [a, b] : m.boundary) {
    const Rational d = geom::squared_distance_to_segment(Point2{0, 0}, a, b);
    if (m.min_width_squared < 0 || d < m.min_width_squared) m.min_width_squared = d;
  }
  if (options.variant == DecentralVariant::Sampled) {
    const double step = options.dtheta_degrees * M_PI / 180.0;
    const int count = std::max(1, static_cast<int>(std::floor(2 * M_PI / step + 1e-9)));
    m.samples.push_back(identity_rotation());
    for (int k = 1; k < count; ++k) m.samples.push_back(rotation_near(k * step, 1e-9));
    for (const ExactRotation& r : m.samples)
      m.sample_intervals.emplace_back(detail::to_interval(r.cos), detail::to_interval(r.sin));
  }
}

NeighbourPairTest::~NeighbourPairTest() = default;

double NeighbourPairTest::min_width() const {
  return std::sqrt(to_double(impl_->min_width_squared));
}

RobotResult NeighbourPairTest::evaluate(const RobotView& view) const {
  const Impl& m = *impl_;
  RobotResult out;
  // (A): the object at its pose does not penetrate this robot: its centre is outside the object
  // and at least r from the boundary (touching is free). Body frame: centre minus reference.
  const Point2 c{view.self.center.x - m.reference.x, view.self.center.y - m.reference.y};
  bool clear = geom::side_of_polygon(c, m.body) == geom::Side::Outside;
  const Rational r2 = view.self.radius * view.self.radius;
  const auto consider = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size() && clear; ++i) {
      if (geom::squared_distance_to_segment(c, ring[i], ring[(i + 1) % ring.size()]) < r2)
        clear = false;
    }
  };
  consider(m.body.outer);
  for (const Ring& h : m.body.holes) consider(h);
  out.clear_of_object = clear;

  // (B): the C-obstacles of this robot and its successor intersect.
  const Point2 d{view.successor.center.x - view.self.center.x,
                 view.successor.center.y - view.self.center.y};
  const Rational reach = view.self.radius + view.successor.radius;
  out.pair.closed = true;
  if (m.options.variant == DecentralVariant::MinWidth) {
    out.pair.closed = m.within_gap_rule(d, reach);
    return out;
  }
  const Rational reach_squared = reach * reach;
  const detail::Interval reach_squared_i = detail::to_interval(reach_squared);
  const detail::IntervalPoint di = detail::to_interval(d);
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    if (!m.closed_at(k, d, di, reach_squared, reach_squared_i)) {
      out.pair.closed = false;
      out.pair.open_orientations.push_back(m.samples[k].angle_estimate());
    }
  }
  return out;
}

DecentralReport decentralized_test(const Scene& scene, const DecentralOptions& options) {
  return decentralized_test(scene, NeighbourPairTest(scene, options), options);
}

DecentralReport decentralized_test(const Scene& scene, const NeighbourPairTest& test,
                                   const DecentralOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  DecentralReport report;
  report.variant = options.variant;
  report.dtheta_degrees = options.dtheta_degrees;
  report.min_width = test.min_width();
  report.preconditions = decentral_preconditions(scene);
  const std::size_t n = scene.robots.size();
  report.polar_order.resize(n);
  for (std::size_t i = 0; i < n; ++i) report.polar_order[i] = i;
  std::stable_sort(
      report.polar_order.begin(), report.polar_order.end(), [&](std::size_t a, std::size_t b) {
        return geom::polar_less(scene.reference, scene.robots[a].center, scene.robots[b].center);
      });
  report.closed = n >= 2;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t self = report.polar_order[k];
    const std::size_t pred = report.polar_order[(k + n - 1) % n];
    const std::size_t succ = report.polar_order[(k + 1) % n];
    RobotResult r =
        test.evaluate(RobotView{n, scene.robots[self], scene.robots[pred], scene.robots[succ]});
    r.robot = self;
    r.pair.robot = self;
    r.pair.successor = succ;
    report.closed = report.closed && r.clear_of_object && r.pair.closed;
    report.robots.push_back(std::move(r));
  }
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace cagecheck
