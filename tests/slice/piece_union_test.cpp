// The union of many convex pieces, built in halves (slice/cobstacle.hpp, union_of_pieces), is the
// set one arrangement of every piece gives (docs/theory.md, "Minkowski sums that keep their
// holes"): compared at every corner of either outline, on and just beside the middle of every
// side, and on a lattice, on the sums of a many-spiked star's pieces and of a plate with a row
// of twenty holes with a disc polygon, where the sums overlap many others and leave holes.
#include "geometry/convex_pieces.hpp"
#include "slice/cobstacle.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

// A star of `spikes` spikes, tips at radius 10 and notches at 4 (rational corners near the
// circle: a few hundredths off is as good a star).
PolygonWithHoles star(int spikes) {
  Ring ring;
  for (int k = 0; k < 2 * spikes; ++k) {
    const double angle = M_PI * k / spikes;
    const double radius = k % 2 == 0 ? 10 : 4;
    Point2 p{Rational(std::lround(100 * radius * std::cos(angle)), 100),
             Rational(std::lround(100 * radius * std::sin(angle)), 100)};
    p.x.canonicalize();  // GMP's arithmetic wants canonical operands
    p.y.canonicalize();
    ring.push_back(p);
  }
  return {ring, {}};
}

// A 99 x 6 plate with twenty 2 x 2 holes in a row (clockwise).

PolygonWithHoles plate_with_holes() {
  PolygonWithHoles p{{{0, 0}, {99, 0}, {99, 6}, {0, 6}}, {}};
  for (int k = 0; k < 20; ++k) {
    const Rational x0(1 + 5 * k);
    p.holes.push_back({{x0, 2}, {x0, 4}, {x0 + 2, 4}, {x0 + 2, 2}});
  }
  return p;
}

std::vector<ConvexPiece> sums_with_disc(const PolygonWithHoles& body, const Rational& radius) {
  const ConvexPiece disc = to_kernel(disc_polygon(radius, 32, DiscBound::Inscribed));
  std::vector<ConvexPiece> out;
  for (const Ring& piece : merged_convex(triangulate(body)))
    out.push_back(convex_sum(to_kernel(piece), disc));
  return out;
}

// Whether p is in no region (free), and whether it is on the covered set's closure.
std::pair<bool, bool> status(const CoverArrangement& g, const KPoint& p) {
  return {g.component_at(p).has_value(), g.in_covered_closure(p)};
}

void check_same_set(const std::vector<ConvexPiece>& pieces) {
  REQUIRE(pieces.size() > 16);  // split at least twice
  std::vector<BoundarySegment> all;
  for (const ConvexPiece& p : pieces) append_piece_boundary(p, all);
  const std::vector<BoundarySegment> whole = CoverArrangement(all).union_boundary();
  const std::vector<BoundarySegment> halves = union_of_pieces(pieces);
  const CoverArrangement a(whole), b(halves);
  CHECK(a.component_count() == b.component_count());
  std::vector<KPoint> probes;
  for (const auto* outline : {&whole, &halves}) {
    for (const BoundarySegment& s : *outline) {
      probes.push_back(s.source);
      const KPoint mid = CGAL::midpoint(s.source, s.target);
      probes.push_back(mid);
      // Just beside the middle, on both sides (a thousandth of the side's length).
      const KVector along = s.target - s.source;
      const KVector normal(-along.y() / 1000, along.x() / 1000);
      probes.push_back(mid + normal);
      probes.push_back(mid - normal);
    }
  }
  for (int x = -16; x <= 200; ++x) {
    for (int y = -16; y <= 22; ++y) probes.push_back(KPoint(FT(x) / 2, FT(y) / 2));
  }
  int free = 0;
  for (const KPoint& p : probes) {
    const auto in_a = status(a, p);
    REQUIRE(in_a == status(b, p));
    free += in_a.first ? 1 : 0;
  }
  CHECK(free > 0);
  CHECK(free < static_cast<int>(probes.size()));
}

}  // namespace

TEST_CASE("a union in halves is the union of one arrangement", "[arrangement]") {
  SECTION("a star of 40 spikes, each piece's sum overlapping its neighbours'") {
    check_same_set(sums_with_disc(star(40), Rational(3, 2)));
  }
  SECTION("a plate with twenty holes, small enough discs to leave them open") {
    const std::vector<ConvexPiece> sums = sums_with_disc(plate_with_holes(), Rational(1, 2));
    check_same_set(sums);
    // The holes stay holes: their centres are free in the union.
    const CoverArrangement g(union_of_pieces(sums));
    for (int k = 0; k < 20; ++k) CHECK(g.component_at(KPoint(FT(2 + 5 * k), FT(3))).has_value());
  }
}
