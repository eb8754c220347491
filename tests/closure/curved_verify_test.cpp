// Curved outlines decided through their inner and outer polygons (docs/theory.md, "Curved
// outlines"): which polygons carry each verdict, a witness valid for the outer polygons, and an
// undecided answer, with its reason, where the tolerance is too coarse to tell.
#include <cagecheck/closure/curved_verify.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/svg_path.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

using namespace cagecheck;

namespace {

CurvedScene curved(const char* name) {
  return load_curved_scene_file(test::data_path(name));
}

// The curved disc of data/curved (radius 1, four cubic curves) with six robots of radius r on a
// ring of radius `ring`.
CurvedScene disc_in_ring(const Rational& ring, const Rational& r) {
  CurvedScene s = curved("curved/disc-in-six-robots.yaml");
  s.scene.robots.clear();
  // Exact points of the ring at multiples of 60 degrees: (1, 0), (1/2, 0.8660254...) rounded.
  const Rational c(1, 2), sn(8660254, 10000000);
  const std::vector<std::pair<Rational, Rational>> dirs{{1, 0},  {c, sn},   {-c, sn},
                                                        {-1, 0}, {-c, -sn}, {c, -sn}};
  for (const auto& [x, y] : dirs) s.scene.robots.push_back(Robot{{ring * x, ring * y}, r});
  return s;
}

}  // namespace

TEST_CASE("a curved disc among robots: cages on the inner polygons, escapes on the outer",
          "[curves][verify]") {
  const CurvedScene caged = curved("curved/disc-in-six-robots.yaml");
  const VerifyReport c = verify_curved(caged);
  CHECK(c.verdict == Verdict::Caged);
  REQUIRE(c.flattening);
  CHECK(c.flattening->carried_by == "inner");
  CHECK_FALSE(c.flattening->outer);  // the inner polygons decided alone

  const CurvedScene open = curved("curved/disc-escapes-wide-ring.yaml");
  const VerifyReport e = verify_curved(open);
  REQUIRE(e.verdict == Verdict::Escapes);
  REQUIRE(e.flattening);
  CHECK(e.flattening->carried_by == "outer");
  REQUIRE(e.witness);
  // The witness is a path of the outer polygons (which lie around the curves), at the default
  // tolerance: the polygons the file's scene holds.
  CHECK(validate_witness(open.scene, *e.witness, open.scene.threshold).valid);
  const auto flat = std::get<FlattenedScene>(flatten(open, default_flatten_tolerance(open)));
  CHECK(validate_witness(flat.outer, *e.witness, std::nullopt).valid);
}

TEST_CASE("a tolerance too coarse for a near-critical gap is undecided, and a finer one decides",
          "[curves][verify]") {
  // Gaps between the robots 1.999 wide (ring 2.299, radius 0.15): the disc, 2 wide, is caged.
  // Within 1/4 of the curves the inner polygon is the octagon of the curves' ends, 1.85 wide,
  // which slides out, while the outer one is caged: undecided, and the reason says so. Within
  // 1/1000 the inner polygon is wider than the gaps.
  const CurvedScene near = disc_in_ring(Rational(2299, 1000), Rational(15, 100));
  VerifyOptions options;
  options.time_limit = 120;
  const VerifyReport coarse = verify_curved(near, options, Rational(1, 4));
  CHECK(coarse.verdict == Verdict::Undecided);
  REQUIRE(coarse.flattening);
  CHECK(coarse.flattening->carried_by.empty());
  CHECK(coarse.flattening->inner == Verdict::Escapes);
  CHECK(coarse.flattening->outer == Verdict::Caged);
  CHECK(coarse.reason.find("finer --flatten-tolerance") != std::string::npos);
  CHECK_FALSE(coarse.witness);
  CHECK_FALSE(coarse.cage);
  const VerifyReport fine = verify_curved(near, options, Rational(1, 1000));
  CHECK(fine.verdict == Verdict::Caged);
  REQUIRE(fine.flattening);
  CHECK(fine.flattening->carried_by == "inner");
}

TEST_CASE("an object overlapping a robot at the pose through its inner polygons is invalid",
          "[curves][verify]") {
  CurvedScene s = curved("curved/disc-in-six-robots.yaml");
  s.scene.robots[0].center = Point2{Rational(13, 10), 0};  // 0.3 deep into the disc
  const VerifyReport r = verify_curved(s);
  CHECK(r.verdict == Verdict::Invalid);
  REQUIRE(r.flattening);
  CHECK(r.flattening->carried_by == "inner");
}

TEST_CASE("scene files with curved outlines: read by the curved reader only", "[curves][io]") {
  CHECK_THROWS_WITH(
      load_scene_file(test::data_path("curved/disc-in-six-robots.yaml")),
      Catch::Contains("curved outlines ('path') are read by verify, check, validate and render"));
  const CurvedScene ring = curved("curved/ring-around-robot.yaml");
  REQUIRE(ring.object);
  CHECK(ring.object->curves.size() == 2);
  // The scene holds the outer polygons at the default tolerance, hole included.
  CHECK(ring.scene.object.holes.size() == 1);
  CHECK(ring.scene.object.outer.size() > 16);
  CHECK(verify_curved(ring).verdict == Verdict::Caged);
}

TEST_CASE("a curved cage's lower bounds are motions of the outer polygons", "[curves][verify]") {
  // At a coarse tolerance the inner polygons move visibly farther than the outer ones: a lower
  // bound taken from the inner scene would exceed what the outer polygons (whose motions the
  // curves can make) are proven to reach at most.
  const CurvedScene s = curved("curved/disc-in-six-robots.yaml");
  const Rational tolerance(1, 20);
  VerifyOptions options;
  options.bounds_tolerance = 0.05;
  const VerifyReport r = verify_curved(s, options, tolerance);
  REQUIRE(r.verdict == Verdict::Caged);
  REQUIRE(r.cage);
  const auto flat = std::get<FlattenedScene>(flatten(s, tolerance));
  const VerifyReport inner = verify(flat.inner, options);
  const VerifyReport outer = verify(flat.outer, options);
  REQUIRE(inner.cage);
  REQUIRE(outer.cage);
  CHECK(inner.cage->max_displacement_lower > outer.cage->max_displacement_upper);
  CHECK(r.cage->max_displacement_lower > 0);
  CHECK(r.cage->max_displacement_lower <= outer.cage->max_displacement_upper);
  CHECK(r.cage->max_displacement_upper >= inner.cage->max_displacement_lower);
}
