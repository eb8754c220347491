// Earlier escapes (IncrementalVerifier; docs/theory.md, "Earlier escapes"): a witness found for
// one scene answers another only where the independent validator passes it for that scene, so
// every reused escape is checked here against the validator again (and under a ceiling, every
// pose against the ceiling), and the scenes it must not answer — a cage, another threshold, a
// pose elsewhere — are verified as before.
#include "closure/retraced_escape.hpp"

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cagecheck;

namespace {

VerifyOptions limited() {
  VerifyOptions o;
  o.max_arcs = 1024;
  o.time_limit = 60;
  return o;
}

}  // namespace

TEST_CASE("an escape found before answers a scene it still lets out", "[earlier-escape]") {
  IncrementalVerifier verifier(limited());
  // The hexagon's ring of six with gaps 1.2 of its width, then the ring drawn in a little (gaps
  // 1.18, still wider than the hexagon's diameter): the first escape, followed again, still gets
  // through.
  const Scene wide = hexagon_ring_scene(6, 1.2);
  const VerifyReport first = verifier.verify(wide);
  REQUIRE(first.verdict == Verdict::Escapes);
  CHECK(verifier.earlier_escapes_reused() == 0);
  const Scene narrower = hexagon_ring_scene(6, 1.18);
  const VerifyReport second = verifier.verify(narrower);
  REQUIRE(second.verdict == Verdict::Escapes);
  REQUIRE(second.witness);
  CHECK(verifier.earlier_escapes_reused() == 1);
  CHECK(second.arcs == 0);
  CHECK(validate_witness(narrower, *second.witness, narrower.threshold).valid);
  CHECK(second.reason.find("earlier verify's escape") != std::string::npos);
}

TEST_CASE("an earlier escape never answers a cage", "[earlier-escape]") {
  IncrementalVerifier verifier(limited());
  REQUIRE(verifier.verify(hexagon_ring_scene(6, 1.2)).verdict == Verdict::Escapes);
  const VerifyReport caged = verifier.verify(hexagon_ring_scene(6, 0.9));
  CHECK(caged.verdict == Verdict::Caged);
  CHECK(verifier.earlier_escapes_reused() == 0);
}

TEST_CASE("an earlier escape answers only the same pose and threshold", "[earlier-escape]") {
  IncrementalVerifier verifier(limited());
  const Scene wide = hexagon_ring_scene(6, 1.2);
  REQUIRE(verifier.verify(wide).verdict == Verdict::Escapes);

  // A threshold: the earlier witness ended beyond the escape radius, not at a threshold; the
  // scene is verified afresh (its own witness ends beyond the threshold).
  Scene bounded = wide;
  bounded.threshold = Rational(1, 10);
  const VerifyReport r = verifier.verify(bounded);
  CHECK(r.verdict == Verdict::Escapes);
  CHECK(verifier.earlier_escapes_reused() == 0);

  // The object moved (another pose): its witnesses start elsewhere.
  Scene shifted = wide;
  for (Point2& p : shifted.object.outer) p.x += Rational(1, 100);
  shifted.reference.x += Rational(1, 100);
  const int before = verifier.earlier_escapes_reused();
  const VerifyReport moved = verifier.verify(shifted);
  CHECK(moved.verdict == verify(shifted, limited()).verdict);
  CHECK(verifier.earlier_escapes_reused() == before);
}

namespace {

// A unit square resting in a U of walls two high (reference point at its base's middle): it gets
// out only with its reference point lifted by 2, over a wall's top.
Scene u_of_walls() {
  Scene s = parse_scene(
      "object:\n  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]\n  reference: [0, 0]\n"
      "robots: []\nobstacles:\n"
      "  - vertices: [[-3, -1], [3, -1], [3, 0], [-3, 0]]\n"
      "  - vertices: [[-3, 0], [-2, 0], [-2, 2], [-3, 2]]\n"
      "  - vertices: [[2, 0], [3, 0], [3, 2], [2, 2]]\n",
      "u.yaml");
  return s;
}

VerifyOptions under(const Rational& level) {
  VerifyOptions o = limited();
  o.ceiling = Ceiling{Point2{Rational(0), Rational(1)}, level};
  return o;
}

}  // namespace

TEST_CASE("under a ceiling an earlier escape is held under it, or refused", "[earlier-escape]") {
  IncrementalVerifier verifier(limited());
  const Scene u = u_of_walls();
  // Under a ceiling at 3 the square gets over a wall (the escape found rises to 8/3); under one
  // at 2.8 the same escape passes as it is; under one at 2.5 it would cut into the far wall held
  // under it, and whatever answers must keep every pose at or below 2.5; under one at 1.5 the
  // square is caged.
  const VerifyReport high = verifier.verify(u, under(Rational(3)));
  REQUIRE(high.verdict == Verdict::Escapes);
  const VerifyReport lower = verifier.verify(u, under(Rational(14, 5)));
  REQUIRE(lower.verdict == Verdict::Escapes);
  REQUIRE(lower.witness);
  CHECK(verifier.earlier_escapes_reused() == 1);
  CHECK(validate_witness(u, *lower.witness, u.threshold).valid);
  for (const WitnessPose& p : lower.witness->poses) CHECK(p.position.y <= Rational(14, 5));
  const VerifyReport held = verifier.verify(u, under(Rational(5, 2)));
  REQUIRE(held.verdict == Verdict::Escapes);
  REQUIRE(held.witness);
  CHECK(validate_witness(u, *held.witness, u.threshold).valid);
  for (const WitnessPose& p : held.witness->poses) CHECK(p.position.y <= Rational(5, 2));
  const int reused = verifier.earlier_escapes_reused();
  const VerifyReport caged = verifier.verify(u, under(Rational(3, 2)));
  CHECK(caged.verdict == Verdict::Caged);
  CHECK(verifier.earlier_escapes_reused() == reused);
}

TEST_CASE("held under a ceiling, no pose of a witness is above it", "[earlier-escape]") {
  EscapeWitness w;
  w.poses.push_back(WitnessPose{Point2{Rational(0), Rational(0)}, identity_rotation(), 0.0});
  w.poses.push_back(WitnessPose{Point2{Rational(1), Rational(3)}, identity_rotation(), 0.0});
  w.poses.push_back(WitnessPose{Point2{Rational(4), Rational(1)}, identity_rotation(), 0.0});
  w.splits = {std::nan(""), std::nan("")};
  // Up along (1, 1): the level x + y <= 2 moves (1, 3) to (0, 2) and (4, 1) to (2.5, -0.5).
  const EscapeWitness held =
      detail::held_under(w, Ceiling{Point2{Rational(1), Rational(1)}, Rational(2)});
  CHECK(held.poses[0].position == w.poses[0].position);
  CHECK(held.poses[1].position == Point2{Rational(0), Rational(2)});
  CHECK(held.poses[2].position == Point2{Rational(5, 2), Rational(-1, 2)});
}

TEST_CASE("an escape followed again keeps to the new scene's clearances", "[earlier-escape]") {
  // The ring at 1.2 escapes. Drawn in to 1.18 its robots come nearer the path, which followed
  // again (steps sized by the new clearances) must pass the validator; in the ring at 0.95 (a
  // cage) whatever the push makes of it must not.
  const Scene wide = hexagon_ring_scene(6, 1.2);
  const VerifyReport first = verify(wide, limited());
  REQUIRE(first.witness);
  const Scene nearer = hexagon_ring_scene(6, 1.18);
  const auto followed = detail::retraced_escape(nearer, *first.witness, detail::Deadline());
  REQUIRE(followed);
  CHECK(validate_witness(nearer, *followed, nearer.threshold).valid);
  const Scene caged = hexagon_ring_scene(6, 0.95);
  REQUIRE(verify(caged, limited()).verdict == Verdict::Caged);
  if (const auto pushed = detail::retraced_escape(caged, *first.witness, detail::Deadline()))
    CHECK_FALSE(validate_witness(caged, *pushed, caged.threshold).valid);
}

TEST_CASE("margin's probes reuse earlier escapes and say so", "[earlier-escape]") {
  MarginOptions o;
  o.verify.time_limit = 60;
  const MarginReport r = robustness_margin(hexagon_ring_scene(8, 0.8), o);
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK(*r.lower <= *r.upper);
  CHECK(r.verifies_from_earlier_escapes > 0);
  CHECK(r.verifies_from_earlier_escapes < r.verifies);
}
