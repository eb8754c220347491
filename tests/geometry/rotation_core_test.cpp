// Rotation cores and swept hulls (geometry/rotation_core, docs/theory.md "Rotation cores"): the
// core must lie in the body turned by every angle of the spread, or the outer model of an arc
// would cover a point that is free at some orientation of the arc and a cage proof could be
// wrong; the swept hull must hold the body so turned, or the inner model would call a point free
// that is covered at some orientation (the validator would refuse the escape). Checked exactly:
// every corner of the core inside R_phi K (both convex) for exact rotations phi certified within
// the spread, both ways, on hand-made bodies and random convex ones about and away from the centre
// of rotation.
#include "geometry/rotation_core.hpp"
#include "geometry/ring_geometry.hpp"
#include "support/exact_rings.hpp"
#include "support/property_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace cagecheck;
using cagecheck::test::ring;
using cagecheck::testing::property;
using detail::rotation_core;

namespace {

// p in the closed convex counter-clockwise ring (exact).
bool in_convex(const Point2& p, const Ring& r) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point2& a = r[i];
    const Point2& b = r[(i + 1) % r.size()];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0) return false;
  }
  return true;
}

Ring turned(const Ring& r, const ExactRotation& rotation) {
  Ring out;
  for (const Point2& p : r) out.push_back(rotation.apply(p));
  return out;
}

// Exact rotations with certified angles in [-alpha, alpha] (alpha = spread.angle_lower): the
// spread itself both ways, the identity, and `count` angles spread over the range.
std::vector<ExactRotation> angles_within(const ExactRotation& spread, int count) {
  std::vector<ExactRotation> out{spread, spread.inverse(), identity_rotation()};
  const double alpha = spread.angle_lower;
  for (int k = 0; k < count; ++k) {
    const double phi = alpha * (2.0 * (k + 0.5) / count - 1);
    const double tolerance = std::clamp(alpha * 1e-3, 1e-15, 0.1);
    const double target = std::clamp(phi, -alpha + 2 * tolerance, alpha - 2 * tolerance);
    const ExactRotation r = target >= 0 ? rotation_near(target, tolerance)
                                        : rotation_near(-target, tolerance).inverse();
    REQUIRE(r.angle_lower >= -alpha);
    REQUIRE(r.angle_upper <= alpha);
    out.push_back(r);
  }
  return out;
}

// The swept hull's claim: the body turned by each angle lies in it (both convex: its corners).
void check_hull_holds(const Ring& body, const ExactRotation& spread, int count) {
  const auto hull = detail::swept_hull(body, spread);
  REQUIRE(hull);
  for (const ExactRotation& r : angles_within(spread, count)) {
    for (const Point2& p : turned(body, r)) {
      INFO("angle " << r.angle_lower << " corner (" << to_double(p.x) << ", " << to_double(p.y)
                    << ")");
      REQUIRE(in_convex(p, *hull));
    }
  }
}

// The core's claim: every corner of the core lies in the body turned by each angle.
void check_core_inside(const Ring& body, const ExactRotation& spread, int count) {
  check_hull_holds(body, spread, count);
  const auto core = rotation_core(body, spread);
  if (!core) return;
  for (const ExactRotation& r : angles_within(spread, count)) {
    const Ring k = turned(body, r);
    for (const Point2& p : *core) {
      INFO("angle " << r.angle_lower << " corner (" << to_double(p.x) << ", " << to_double(p.y)
                    << ")");
      REQUIRE(in_convex(p, k));
    }
  }
}

// Andrew's monotone chain, exact: the counter-clockwise hull without collinear corners.
Ring hull_of(std::vector<Point2> points) {
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Ring h(2 * points.size());
  std::size_t k = 0;
  for (std::size_t pass = 0; pass < 2; ++pass) {
    const std::size_t floor = k;
    for (const Point2& p : points) {
      while (k >= floor + 2 && geom::orientation(h[k - 2], h[k - 1], p) <= 0) --k;
      h[k++] = p;
    }
    --k;  // the last point starts the other chain
    std::reverse(points.begin(), points.end());
  }
  h.resize(k);
  return h;
}

}  // namespace

TEST_CASE("the core of a square about its centre keeps its sides at h cos alpha", "[core]") {
  const Ring square = ring({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  const ExactRotation spread = rotation_near(0.1, 1e-4);
  const auto core = rotation_core(square, spread);
  REQUIRE(core);
  // The middle constraint of each side: the core reaches exactly cos(alpha) along each axis, and
  // no farther in any direction than the square's inscribed circle.
  Rational max_x = -10;
  for (const Point2& p : *core) {
    max_x = std::max(max_x, p.x);
    CHECK(p.x * p.x + p.y * p.y <= Rational(2));
  }
  CHECK(max_x == spread.cos);
  CHECK(in_convex(Point2{spread.cos, Rational(0)}, *core));
  // Its corners are cut: the square's corner (1, 1) turned either way leaves the core.
  CHECK_FALSE(in_convex(Point2{Rational(1), Rational(1)}, *core));
  // It keeps far more than erosion by rho alpha = sqrt(2) * 0.1 would: the point at distance
  // 0.99 along an axis is inside.
  CHECK(in_convex(Point2{Rational(99, 100), Rational(0)}, *core));
  check_core_inside(square, spread, 40);
}

TEST_CASE("cores of bodies away from the centre, and spreads too wide for one", "[core]") {
  // A triangle not containing the centre of rotation: edges with h < 0 keep only the two
  // turned constraints.
  const Ring far = ring({{3, 1}, {5, 1}, {4, 3}});
  for (const double alpha : {0.01, 0.1, 0.3, 0.69}) {
    INFO("alpha " << alpha);
    const ExactRotation spread = rotation_near(alpha, 1e-4);
    check_core_inside(far, spread, 25);
    check_core_inside(ring({{0, 0}, {4, 0}, {0, 1}}), spread, 25);  // centre at a corner
  }
  // A thin body turned far: nothing is left.
  CHECK_FALSE(rotation_core(ring({{3, 0}, {5, 0}, {5, 1}, {3, 1}}), rotation_near(0.6, 1e-3)));
  // Beyond kMaxCoreSpread no core and no hull is claimed.
  CHECK_FALSE(rotation_core(ring({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), rotation_near(0.8, 1e-3)));
  CHECK_FALSE(
      detail::swept_hull(ring({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), rotation_near(0.8, 1e-3)));
}

TEST_CASE("properties: a rotation core lies in every turned body", "[core][property]") {
  property("rotation cores of random convex bodies", 60, [] {
    // A random convex body: the hull of random points, offset from the centre of rotation.
    const int n = *rc::gen::inRange(3, 12);
    const int offset_x = *rc::gen::inRange(-6, 7);
    const int offset_y = *rc::gen::inRange(-6, 7);
    std::vector<Point2> points;
    for (int i = 0; i < n; ++i) {
      points.push_back(Point2{Rational(*rc::gen::inRange(-40, 41), 10) + offset_x,
                              Rational(*rc::gen::inRange(-40, 41), 10) + offset_y});
    }
    const Ring body = hull_of(points);
    RC_PRE(body.size() >= 3);
    const double alpha = *rc::gen::inRange(1, 690) / 1000.0;
    const ExactRotation spread = rotation_near(alpha, std::clamp(alpha / 100, 1e-15, 0.1));
    check_core_inside(body, spread, 12);
  });
}
