// The intersection of half-planes at once (geometry/convex_clip.hpp, half_plane_polygon) against
// clipping by one half-plane after another (clipped_convex): the same set, exactly, wherever it
// answers, and no answer where the intersection has no interior (docs/theory.md, "Objects with
// convex holes").
#include "geometry/convex_clip.hpp"
#include "geometry/ring_geometry.hpp"
#include "support/exact_rings.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

// A convex polygon of `n` corners near a circle of radius 100 (rational corners).
Ring random_convex(std::mt19937_64& random, int n) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * (k + jitter(random)) / n;
    Point2 p{Rational(std::lround(1000 * 100 * std::cos(angle)), 1000),
             Rational(std::lround(1000 * 100 * std::sin(angle)), 1000)};
    p.x.canonicalize();  // GMP's arithmetic wants canonical operands
    p.y.canonicalize();
    ring.push_back(p);
  }
  return ring;
}

// The ring's edges as half-planes, each moved in by `inward` (in the units of its normal).
std::vector<HalfPlane> moved_in(const Ring& ring, const std::vector<Rational>& inward) {
  std::vector<HalfPlane> out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    const Rational nx = b.y - a.y, ny = a.x - b.x;
    out.push_back(HalfPlane{nx, ny, nx * a.x + ny * a.y - inward[i]});
  }
  return out;
}

// Clipping, collinear corners dropped.
Ring by_clipping(const Ring& start, const std::vector<HalfPlane>& planes) {
  Ring left = start;
  for (const HalfPlane& h : planes) {
    if (left.size() >= 3) left = clipped_convex(left, h);
  }
  return geom::left_turning_corners(left);
}

}  // namespace

TEST_CASE("half-planes met at once give what clipping gives", "[geometry][clip]") {
  std::mt19937_64 random(40);
  int polygons = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(3, 80)(random);
    const Ring ring = random_convex(random, n);
    // Edges moved in by up to 200 units (a ring of radius 100): from untouched through
    // edges dropping out to nothing left.
    const int scale = std::uniform_int_distribution<int>(0, 200)(random);
    std::vector<Rational> inward;
    for (int i = 0; i < n; ++i) {
      const Point2& a = ring[i];
      const Point2& b = ring[(i + 1) % n];
      const double length = std::hypot(to_double(b.x - a.x), to_double(b.y - a.y));
      inward.push_back(Rational(
          std::lround(length * scale * std::uniform_real_distribution<double>(0, 1)(random))));
    }
    std::vector<HalfPlane> planes = moved_in(ring, inward);
    std::shuffle(planes.begin(), planes.end(), random);  // any order in
    const Ring clipped = by_clipping(ring, planes);
    const std::optional<Ring> met = half_plane_polygon(planes);
    INFO("trial " << trial << ", " << n << " corners, moved in up to " << scale);
    if (met) {
      ++polygons;
      REQUIRE(test::same_cyclic_ring(*met, clipped));
    } else {
      ++none;
      REQUIRE(clipped.size() < 3);  // no polygon with interior
    }
  }
  CHECK(polygons > 50);
  CHECK(none > 20);
}

TEST_CASE("half-planes that leave a segment, a point or an open strip give no polygon",
          "[geometry][clip]") {
  // The unit square's left and right sides moved in to meet: the segment x = 1/2.
  const Ring square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK_FALSE(half_plane_polygon(moved_in(square, {0, Rational(1, 2), 0, Rational(1, 2)})));
  // All four to the middle: a point.
  CHECK_FALSE(half_plane_polygon(
      moved_in(square, {Rational(1, 2), Rational(1, 2), Rational(1, 2), Rational(1, 2)})));
  // Two parallel half-planes alone bound nothing.
  CHECK_FALSE(half_plane_polygon({HalfPlane{1, 0, 1}, HalfPlane{-1, 0, 1}}));
  // And the square itself, given twice and out of order, is the square.
  std::vector<HalfPlane> twice = moved_in(square, {0, 0, 0, 0});
  const std::vector<HalfPlane> again = twice;
  twice.insert(twice.begin(), again.rbegin(), again.rend());
  const std::optional<Ring> met = half_plane_polygon(twice);
  REQUIRE(met);
  CHECK(test::same_cyclic_ring(*met, square));
}
