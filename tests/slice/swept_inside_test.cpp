// A hole's cut-out {x : x - P inside Y} (slice/holed_body.hpp, swept_inside) against exact
// membership: a lattice point is in the ring it gives exactly when every corner of x - P is in
// Y; and the same ring as Y's edges moved in by P's reach found by trying every corner of P.
// The reach is found from a candidate corner that doubles pick (docs/theory.md, "Objects with
// convex holes"), so near-ties between corners and corners in a line are tried on purpose.
#include "slice/holed_body.hpp"

#include "geometry/convex_clip.hpp"
#include "geometry/ring_geometry.hpp"
#include "support/exact_rings.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

Rational exact(long numerator, long denominator) {
  Rational r(numerator, denominator);
  r.canonicalize();  // GMP's arithmetic wants canonical operands
  return r;
}

// A convex counter-clockwise polygon of `n` corners near a circle of radius `r` about the origin.
Ring random_convex(std::mt19937_64& random, int n, double r) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * (k + jitter(random)) / n;
    ring.push_back(Point2{exact(std::lround(1000 * r * std::cos(angle)), 1000),
                          exact(std::lround(1000 * r * std::sin(angle)), 1000)});
  }
  return ring;
}

// Closed membership in a convex counter-clockwise ring.
bool in_convex(const Point2& x, const Ring& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (geom::orientation(ring[i], ring[(i + 1) % ring.size()], x) < 0) return false;
  }
  return true;
}

bool every_corner_inside(const Point2& x, const Ring& p, const Ring& y) {
  for (const Point2& q : p) {
    if (!in_convex(Point2{x.x - q.x, x.y - q.y}, y)) return false;
  }
  return true;
}

// Y's edges moved in by the reach of every corner of P, tried one by one, then clipped in turn.
Ring by_every_corner(const Ring& y, const Ring& p) {
  Ring left = y;
  for (std::size_t i = 0; i < y.size() && left.size() >= 3; ++i) {
    const Point2& a = y[i];
    const Point2& b = y[(i + 1) % y.size()];
    const Rational dx = b.x - a.x, dy = b.y - a.y;
    Rational reach = 0;
    for (const Point2& q : p) reach = std::max(reach, Rational(dx * q.y - dy * q.x));
    left = clipped_convex(left, HalfPlane{dy, -dx, dy * a.x - dx * a.y - reach});
  }
  return geom::left_turning_corners(left);
}

}  // namespace

TEST_CASE("a hole's cut-out holds exactly the points whose moved disc fits the hole",
          "[slice][holes]") {
  std::mt19937_64 random(41);
  // A square with a corner in the middle of each side (corners in a line: the reach along a
  // side's normal is taken by three corners at once), and disc polygons of 8 to 128 corners
  // (neighbouring corners nearly tie along most directions).
  const Ring square_with_midpoints{{-4, -4}, {0, -4}, {4, -4}, {4, 0},
                                   {4, 4},   {0, 4},  {-4, 4}, {-4, 0}};
  std::vector<Ring> discs{square_with_midpoints};
  for (int corners : {8, 32, 128}) {
    discs.push_back(disc_polygon(5, corners, DiscBound::Inscribed));
    discs.push_back(disc_polygon(exact(37, 10), corners, DiscBound::Circumscribed));
  }
  // Holes with sides parallel to the square's (three corners tie for the largest reach, the
  // middle one too: its neighbours confirm nothing there), then random ones.
  const std::vector<Ring> fixed{{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}},
                                {{-9, -6}, {0, -6}, {9, -6}, {9, 6}, {-9, 6}},
                                {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}};
  int nonempty = 0, empty = 0;
  for (int trial = 0; trial < 63; ++trial) {
    const bool square = trial < 3;
    const Ring y = square ? fixed[static_cast<std::size_t>(trial)]
                          : random_convex(random, std::uniform_int_distribution<int>(3, 60)(random),
                                          3 + 2 * (trial % 8));
    const Ring& p = square ? discs.front() : discs[static_cast<std::size_t>(trial) % discs.size()];
    INFO("trial " << trial << ", " << y.size() << " corners, disc of " << p.size());
    const std::optional<Ring> cut = swept_inside(y, p);
    const Ring reference = by_every_corner(y, p);
    if (cut && !cut->empty()) {
      ++nonempty;
      REQUIRE(test::same_cyclic_ring(*cut, reference));
    } else {
      ++empty;
      REQUIRE(reference.size() < 3);
    }
    // Membership on a lattice of step 1/2 over the hole's box.
    for (int i = -40; i <= 40; ++i) {
      for (int j = -40; j <= 40; ++j) {
        const Point2 x{exact(i, 2), exact(j, 2)};
        const bool inside = cut && !cut->empty() && in_convex(x, *cut);
        INFO("x = (" << i << "/2, " << j << "/2)");
        REQUIRE(inside == every_corner_inside(x, p, y));
      }
    }
  }
  CHECK(nonempty > 20);
  CHECK(empty > 5);
}
