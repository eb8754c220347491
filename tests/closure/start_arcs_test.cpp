// Starting from earlier arcs (VerifyOptions::start_arcs, IncrementalVerifier; docs/theory.md,
// "Starting from earlier arcs"): the partition a verify starts from must still be halvings of the
// first arcs, each with a sample inside it and an epsilon that bounds every point's motion over
// it (the Lemma), covering the period without gap or overlap; then the proofs are the same, and
// a verify from any start arcs must prove what a fresh one proves.
#include "closure/arc_partition.hpp"
#include "slice/slice_builder.hpp"
#include "support/property_support.hpp"

#include <cagecheck/closure/incremental_verifier.hpp>
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::testing::generated_scenes;
using cagecheck::testing::property;

namespace {

// The invariants every proof over the arcs rests on: contiguous cover of [0, period], each
// sample's exact angle inside its arc, epsilon >= rho * (largest angle from the sample to an end).
void check_partition(const ArcPartition& p, const Rational& rho) {
  REQUIRE(p.size() >= p.first_arcs());
  double at = 0;
  for (std::size_t id : p.order()) {
    const Arc& a = p.arc(id);
    CHECK(a.lo == at);
    CHECK(a.lo < a.hi);
    CHECK(a.sample.angle_lower >= a.lo);
    CHECK(a.sample.angle_upper <= a.hi);
    const double delta = std::max(a.hi - a.sample.angle_lower, a.sample.angle_upper - a.lo);
    CHECK(a.epsilon >= rho * Rational(delta));
    at = a.hi;
  }
  CHECK(at == p.period_up());
}

std::vector<std::pair<double, double>> arcs_of(const ArcPartition& p) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t id : p.order()) out.emplace_back(p.arc(id).lo, p.arc(id).hi);
  return out;
}

// A partition refined at random, as refinement rounds would leave it.
ArcPartition randomly_refined(const Rational& rho, int symmetry, std::mt19937& random, int rounds) {
  ArcPartition p(rho, 16, symmetry);
  p.cover_circle();
  for (int r = 0; r < rounds; ++r) {
    std::set<std::size_t> some;
    for (std::size_t id : p.order()) {
      if (random() % 3 == 0) some.insert(id);
    }
    p.split(some);
  }
  return p;
}

}  // namespace

TEST_CASE("start arcs: halvings of the first arcs covering the period, as fine as asked",
          "[start-arcs]") {
  const Rational rho(3, 2);
  std::mt19937 random(20261224);
  for (const int symmetry : {1, 2, 4}) {
    for (int trial = 0; trial < 6; ++trial) {
      const ArcPartition earlier = randomly_refined(rho, symmetry, random, 2 + trial);
      // From an earlier partition's own arcs: that partition again, exactly.
      ArcPartition again(rho, 16, symmetry);
      again.cover_circle(arcs_of(earlier), 1u << 20);
      check_partition(again, rho);
      CHECK(arcs_of(again) == arcs_of(earlier));

      // From arcs that are no partition's (random windows, some beyond the period, some
      // reversed or empty): still a partition of halvings, no arc with a start arc it overlaps
      // narrower than three quarters of it.
      std::vector<std::pair<double, double>> odd;
      std::uniform_real_distribution<double> angle(-0.5, 7.0), width(1e-4, 0.5);
      for (int k = 0; k < 12; ++k) {
        const double lo = angle(random);
        odd.emplace_back(lo, lo + (k % 5 == 0 ? -width(random) : width(random)));
      }
      ArcPartition guided(rho, 16, symmetry);
      guided.cover_circle(odd, 1u << 20);
      check_partition(guided, rho);
      for (std::size_t id : guided.order()) {
        const Arc& a = guided.arc(id);
        for (const auto& [lo, hi] : odd) {
          if (lo >= hi || lo < 0 || hi > guided.period_up()) continue;
          if (lo < a.hi && hi > a.lo) CHECK(hi - lo >= 0.75 * (a.hi - a.lo));
        }
      }

      // The arc limit holds: a start that would need more arcs stops at the last level within it.
      ArcPartition capped(rho, 16, symmetry);
      const std::size_t cap = earlier.size() / 2 + capped.first_arcs();
      capped.cover_circle(arcs_of(earlier), cap);
      check_partition(capped, rho);
      CHECK(capped.size() <= std::max(cap, capped.first_arcs()));
    }
  }
}

TEST_CASE("the coarser of two partitions at each orientation", "[start-arcs]") {
  const Rational rho(1);
  std::mt19937 random(11);
  for (int trial = 0; trial < 8; ++trial) {
    const ArcPartition p = randomly_refined(rho, 1, random, 3 + trial % 3);
    // q refines p further: the coarser of the two is p.
    ArcPartition q(rho, 16, 1);
    q.cover_circle(arcs_of(p), 1u << 20);
    std::set<std::size_t> some;
    for (std::size_t id : q.order()) {
      if (random() % 2 == 0) some.insert(id);
    }
    q.split(some);
    const StartArcs fine{arcs_of(q), 128}, coarse{arcs_of(p), 64};
    CHECK(coarser_arcs(fine, coarse).arcs == arcs_of(p));
    CHECK(coarser_arcs(coarse, fine).arcs == arcs_of(p));
    CHECK(coarser_arcs(fine, coarse).disc_vertices == 64);
    CHECK(coarser_arcs(fine, fine).arcs == arcs_of(q));
    // Two unrelated refinements: a partition of the period whose every arc is one of theirs and
    // lies inside no arc of either but itself.
    const ArcPartition r = randomly_refined(rho, 1, random, 4);
    const StartArcs meet = coarser_arcs(fine, StartArcs{arcs_of(r), 32});
    double at = 0;
    for (const auto& [lo, hi] : meet.arcs) {
      CHECK(lo == at);
      at = hi;
      const auto inside = [&, lo = lo, hi = hi](const std::pair<double, double>& other) {
        return other.first <= lo && hi <= other.second && (other.first < lo || hi < other.second);
      };
      for (const auto& other : arcs_of(q)) CHECK_FALSE(inside(other));
      for (const auto& other : arcs_of(r)) CHECK_FALSE(inside(other));
    }
    CHECK(at == p.period_up());
  }
  // No escape: the cage's arcs; no cage: a fresh start.
  const StartArcs cage{{{0.0, 1.0}, {1.0, 2.0}}, 64};
  CHECK(coarser_arcs(cage, {}).arcs == cage.arcs);
  CHECK(coarser_arcs({}, cage).arcs.empty());
}

TEST_CASE("start arcs applied to options: the arcs, and the corners within the maximum",
          "[start-arcs]") {
  VerifyOptions o;
  o.disc_vertices = 32;
  o.max_disc_vertices = 128;
  const StartArcs none;
  CHECK(none.applied_to(o).start_arcs.empty());
  CHECK(none.applied_to(o).disc_vertices == 32);
  const StartArcs some{{{0.0, 0.5}}, 512};
  CHECK(some.applied_to(o).start_arcs == some.arcs);
  CHECK(some.applied_to(o).disc_vertices == 128);
  const StartArcs few{{{0.0, 0.5}}, 8};
  CHECK(few.applied_to(o).disc_vertices == 32);
  // A report without an arc graph (an escape found before it) starts nothing.
  VerifyReport slid;
  slid.arcs = 0;
  slid.arc_spans.push_back(ArcSpan{0.0, 1.0, identity_rotation(), false, false});
  CHECK(StartArcs::of(slid).arcs.empty());
}

TEST_CASE("a verify from earlier arcs proves what a fresh one proves", "[start-arcs]") {
  VerifyOptions fresh;
  fresh.max_arcs = 1024;
  fresh.time_limit = 120;
  // A cage near its critical gap, an escape just past it, and a nonconvex star.
  const std::vector<Scene> scenes{hexagon_ring_scene(6, 0.995), hexagon_ring_scene(6, 1.004),
                                  generate_scene("star", 5, 3)};
  std::mt19937 random(7);
  for (const Scene& scene : scenes) {
    const VerifyReport alone = verify(scene, fresh);
    REQUIRE((alone.verdict == Verdict::Caged || alone.verdict == Verdict::Escapes));
    const Rational rho = SliceBuilder(scene).rho();
    const std::vector<std::vector<std::pair<double, double>>> starts{
        arcs_of(randomly_refined(rho, alone.symmetry, random, 3)),
        arcs_of(randomly_refined(rho, alone.symmetry, random, 6)),
        {{0.1, 0.1001}, {2.0, 2.05}}};
    for (const auto& start : starts) {
      VerifyOptions o = fresh;
      o.start_arcs = start;
      const VerifyReport from = verify(scene, o);
      CHECK(from.verdict == alone.verdict);
      if (from.witness) CHECK(validate_witness(scene, *from.witness, scene.threshold).valid);
    }
  }
}

TEST_CASE("an incremental verifier starts from the last cage of the same object", "[start-arcs]") {
  VerifyOptions o;
  o.max_arcs = 1024;
  IncrementalVerifier verifier(o);
  // The hexagon's ring of six shrunk step by step towards its critical gap, then one escape.
  const std::vector<double> gaps{0.9, 0.97, 0.99, 1.01, 0.995};
  std::vector<Verdict> verdicts;
  for (const double g : gaps) {
    const Scene s = hexagon_ring_scene(6, g);
    const VerifyReport r = verifier.verify(s);
    CHECK(r.verdict == verify(s, o).verdict);
    verdicts.push_back(r.verdict);
  }
  CHECK(verdicts.front() == Verdict::Caged);
  CHECK(verdicts[3] == Verdict::Escapes);
  CHECK(verifier.verifies() == 5);
  // The first verify had no earlier cage; every later one had the first's (or a later one's).
  CHECK(verifier.started_from_earlier_arcs() == 4);

  // Another object: a fresh start.
  const Scene other = generate_scene("star", 5, 3);
  const int before = verifier.started_from_earlier_arcs();
  verifier.verify(other);
  CHECK(verifier.started_from_earlier_arcs() == before);
}

TEST_CASE("margin's probes start from earlier cages and say so", "[start-arcs]") {
  MarginOptions o;
  o.verify.time_limit = 60;
  const MarginReport r = robustness_margin(hexagon_ring_scene(4, 0.8), o);
  REQUIRE(r.lower);
  REQUIRE(r.upper);
  CHECK(*r.lower <= *r.upper);
  CHECK(r.verifies_from_earlier_arcs > 0);
  CHECK(r.verifies_from_earlier_arcs < r.verifies);
}

TEST_CASE("properties: a verify from another scene's arcs proves what a fresh one proves",
          "[property][start-arcs]") {
  property("verdicts are the same from a related scene's final arcs", 6, [] {
    const Scene scene = *generated_scenes();
    VerifyOptions o;
    o.max_arcs = 256;
    o.time_limit = 120;
    const VerifyReport alone = verify(scene, o);
    RC_PRE(alone.verdict == Verdict::Caged || alone.verdict == Verdict::Escapes);
    // The same scene with its first robot shrunk: what margin's next probe would start from.
    Scene smaller = scene;
    RC_PRE(!smaller.robots.empty());
    smaller.robots[0].radius = smaller.robots[0].radius * Rational(9, 10);
    const VerifyReport related = verify(smaller, o);
    RC_PRE(!related.arc_spans.empty());
    VerifyOptions from = o;
    for (const ArcSpan& a : related.arc_spans) from.start_arcs.emplace_back(a.lo, a.hi);
    from.disc_vertices = related.disc_vertices;
    const VerifyReport seeded = verify(scene, from);
    RC_PRE(seeded.verdict == Verdict::Caged || seeded.verdict == Verdict::Escapes);
    RC_ASSERT(seeded.verdict == alone.verdict);
    if (seeded.witness) RC_ASSERT(validate_witness(scene, *seeded.witness, scene.threshold).valid);
  });
}
