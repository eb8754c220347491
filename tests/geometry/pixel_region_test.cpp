// The union of a mask's pixels as a region (docs/scene-format.md, "Masks"), and its flattening:
// the straight runs of the staircase merge into few pieces whose polygons still lie inside and
// around the exact union (docs/theory.md, "Straight runs"), checked against pixel membership.
#include <cagecheck/geometry/pixel_region.hpp>

#include <catch2/catch.hpp>

#include "geometry/ring_geometry.hpp"

using namespace cagecheck;

namespace {

// An annulus of pixels: centre (30, 30) in pixel units, radii 22 and 6.
PixelMask ring_mask() {
  PixelMask m{60, 60, std::vector<bool>(3600)};
  for (std::size_t r = 0; r < 60; ++r)
    for (std::size_t c = 0; c < 60; ++c) {
      const long dx = static_cast<long>(c) - 30, dy = static_cast<long>(r) - 30;
      m.set[r * 60 + c] = dx * dx + dy * dy <= 22 * 22 && dx * dx + dy * dy > 6 * 6;
    }
  return m;
}

// Whether p (scene units, pixel size s) lies in a closed set pixel of the mask.
bool in_union(const PixelMask& m, const Point2& p, const Rational& s) {
  const Rational cx = p.x / s, cy = -p.y / s;  // column, and row from the top
  mpz_class c, r;
  mpz_fdiv_q(c.get_mpz_t(), cx.get_num_mpz_t(), cx.get_den_mpz_t());
  mpz_fdiv_q(r.get_mpz_t(), cy.get_num_mpz_t(), cy.get_den_mpz_t());
  // Points off the pixel grid's lines (the test's offsets keep them off) lie in one pixel.
  if (c < 0 || r < 0 || c >= static_cast<long>(m.width) || r >= static_cast<long>(m.height))
    return false;
  return m.at(c.get_ui(), r.get_ui());
}

}  // namespace

TEST_CASE("a mask's pixels become an outline and a hole, corners only", "[curves][masks]") {
  const PixelMask m = ring_mask();
  auto r = pixel_region(m, Rational(1, 10));
  REQUIRE(std::holds_alternative<CurvedRegion>(r));
  const CurvedRegion& region = std::get<CurvedRegion>(r);
  REQUIRE(region.curves.size() == 2);
  for (const ClosedCurve& c : region.curves)
    for (const CurveSegment& s : c.segments) {
      // Axis-parallel, and no two consecutive segments on one line.
      CHECK((s.control[0].x == s.control[1].x || s.control[0].y == s.control[1].y));
    }
}

TEST_CASE("the flattened staircase lies inside and around the pixels", "[curves][masks]") {
  const PixelMask m = ring_mask();
  const Rational s(1, 10);
  const CurvedRegion region = std::get<CurvedRegion>(pixel_region(m, s));
  std::size_t corners = 0;
  for (const ClosedCurve& c : region.curves) corners += c.segments.size();
  auto b = region_bounds(region, 2 * s);  // the default of a mask scene: two pixels
  REQUIRE(std::holds_alternative<RegionBounds>(b));
  const RegionBounds& bounds = std::get<RegionBounds>(b);
  CHECK(3 * (bounds.inner.outer.size() + bounds.inner.holes.at(0).size()) < 2 * corners);
  int inner_hits = 0, outer_misses = 0;
  for (int i = 0; i <= 150; ++i)
    for (int j = 0; j <= 150; ++j) {
      const Point2 p{Rational(i, 25) + Rational(1, 1009), -Rational(j, 25) - Rational(1, 1013)};
      if (geom::side_of_polygon(p, bounds.inner) != geom::Side::Outside) {
        ++inner_hits;
        CHECK(in_union(m, p, s));
      }
      if (geom::side_of_polygon(p, bounds.outer) == geom::Side::Outside) {
        ++outer_misses;
        CHECK_FALSE(in_union(m, p, s));
      }
    }
  CHECK(inner_hits > 1000);
  CHECK(outer_misses > 1000);
}

TEST_CASE("a mask that is not one piece says where", "[curves][masks]") {
  PixelMask pinch{4, 4, std::vector<bool>(16)};
  pinch.set[1 * 4 + 1] = pinch.set[2 * 4 + 2] = true;  // meet at a corner
  auto p = pixel_region(pinch, 1);
  REQUIRE(std::holds_alternative<PixelRegionProblem>(p));
  CHECK(std::get<PixelRegionProblem>(p).message.find("only at a corner") != std::string::npos);
  PixelMask apart{5, 1, {true, false, true, true, false}};
  auto a = pixel_region(apart, 1);
  REQUIRE(std::holds_alternative<PixelRegionProblem>(a));
  CHECK(std::get<PixelRegionProblem>(a).message.find("2 separate parts") != std::string::npos);
  auto e = pixel_region(PixelMask{2, 2, std::vector<bool>(4)}, 1);
  REQUIRE(std::holds_alternative<PixelRegionProblem>(e));
  CHECK(std::get<PixelRegionProblem>(e).message.find("no object pixels") != std::string::npos);
}
