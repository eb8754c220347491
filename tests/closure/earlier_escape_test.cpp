// Earlier escapes (IncrementalVerifier; docs/theory.md, "Earlier escapes"): a witness found for
// one scene answers another only where the independent validator passes it for that scene, so
// every reused escape is checked here against the validator again, and the scenes it must not
// answer — a cage, another threshold, a ceiling — are verified as before.
#include "closure/retraced_escape.hpp"

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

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

TEST_CASE("an earlier escape is not offered under a ceiling", "[earlier-escape]") {
  IncrementalVerifier verifier(limited());
  const Scene wide = hexagon_ring_scene(6, 1.2);
  REQUIRE(verifier.verify(wide).verdict == Verdict::Escapes);
  VerifyOptions ceiling = limited();
  ceiling.ceiling = Ceiling{Point2{Rational(0), Rational(1)}, Rational(100)};
  const VerifyReport r = verifier.verify(hexagon_ring_scene(6, 1.18), ceiling);
  CHECK(verifier.earlier_escapes_reused() == 0);
  CHECK(r.reason.find("earlier verify's escape") == std::string::npos);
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
