// Properties a wrong verdict would break (issue 5, docs/testing.md): invariance under exact rigid
// motions, scaling, robot order and polygon orientation; monotonicity in the robots; soundness
// cross-checks between verify, its witnesses, the independent validator and the slice.
#include "support/fraction.hpp"
#include "support/property_support.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/slice/free_slice.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <algorithm>
#include <cstdlib>
#include <random>

using namespace cagecheck;
using cagecheck::testing::generated_scenes;
using cagecheck::testing::property;

namespace {

// Bounded work per case: a near-critical scene ends undecided (no claim) instead of taking long.
// The arc limit, not the clock, bounds it, so a case gives the same answer on any machine.
// A witness that fails validation is reported as undecided with an internal-error reason; no
// property may meet one (an undecided verdict alone claims nothing, that one reveals a bug).
// CAGECHECK_PROPERTY_MAX_ARCS lowers the arc limit where verify runs slowly (the sanitizer run).
VerifyReport check(const Scene& scene, bool cage_window = true, double bounds_tolerance = 1) {
  VerifyOptions options;
  options.cage_window = cage_window;
  options.bounds_tolerance = bounds_tolerance;
  const char* arcs = std::getenv("CAGECHECK_PROPERTY_MAX_ARCS");
  options.max_arcs = arcs ? std::max(4, std::atoi(arcs)) : 256;
  options.time_limit = 120;
  VerifyReport r = verify(scene, options);
  RC_ASSERT(r.reason.find("internal error") == std::string::npos);
  return r;
}

bool decided(Verdict v) {
  return v == Verdict::Caged || v == Verdict::Escapes || v == Verdict::Immobilized;
}

Point2 moved(const Point2& p, const Rational& c, const Rational& s, const Point2& t) {
  return Point2{c * p.x - s * p.y + t.x, s * p.x + c * p.y + t.y};
}

// The whole scene under an exact rotation and a translation.
Scene rigidly_moved(Scene scene, const ExactRotation& r, const Point2& t) {
  const Rational& c = r.cos;
  const Rational& s = r.sin;
  for (Point2& p : scene.object.outer) p = moved(p, c, s, t);
  for (Ring& h : scene.object.holes) {
    for (Point2& p : h) p = moved(p, c, s, t);
  }
  scene.reference = moved(scene.reference, c, s, t);
  for (Robot& r : scene.robots) r.center = moved(r.center, c, s, t);
  for (Obstacle& o : scene.obstacles) {
    for (Point2& p : o.vertices) p = moved(p, c, s, t);
  }
  return scene;
}

Scene scaled(Scene scene, const Rational& k) {
  auto scale = [&](Point2& p) { p = Point2{p.x * k, p.y * k}; };
  for (Point2& p : scene.object.outer) scale(p);
  for (Ring& h : scene.object.holes) std::for_each(h.begin(), h.end(), scale);
  scale(scene.reference);
  for (Robot& r : scene.robots) {
    scale(r.center);
    r.radius *= k;
  }
  for (Obstacle& o : scene.obstacles) std::for_each(o.vertices.begin(), o.vertices.end(), scale);
  if (scene.threshold) *scene.threshold *= k;
  return scene;
}

// Robots shuffled and every polygon's vertex order reversed, written to text and read back: the
// reader must restore the orientation.
Scene reordered(Scene scene, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::shuffle(scene.robots.begin(), scene.robots.end(), random);
  std::reverse(scene.object.outer.begin(), scene.object.outer.end());
  for (Ring& h : scene.object.holes) std::reverse(h.begin(), h.end());
  for (Obstacle& o : scene.obstacles) std::reverse(o.vertices.begin(), o.vertices.end());
  scene.reference_given = true;
  return parse_scene(scene_to_yaml(scene), "reordered.yaml");
}

// A point strictly inside the object, in world coordinates at the file's pose, relative to the
// reference: just inside the middle of the outer ring's first edge (counter-clockwise: the
// interior is on the left).
Point2 interior_offset(const Scene& scene) {
  const Point2& a = scene.object.outer[0];
  const Point2& b = scene.object.outer[1];
  const Rational inward = Rational(1, 1000);
  return Point2{(a.x + b.x) / 2 - inward * (b.y - a.y) - scene.reference.x,
                (a.y + b.y) / 2 + inward * (b.x - a.x) - scene.reference.y};
}

}  // namespace

TEST_CASE("properties: invariance", "[property][invariance]") {
  property("an exact rigid motion leaves the verdict unchanged", 6, [] {
    const Scene scene = *generated_scenes();
    const ExactRotation r = cagecheck::testing::pythagorean_rotation();
    const Point2 t{test::fraction(*rc::gen::inRange(-40, 41), 8),
                   test::fraction(*rc::gen::inRange(-40, 41), 8)};
    const Verdict before = check(scene).verdict;
    RC_PRE(decided(before));
    const Verdict after = check(rigidly_moved(scene, r, t)).verdict;
    RC_PRE(decided(after));  // a limit met by the moved scene only: nothing to compare
    RC_CLASSIFY(before == Verdict::Caged, "caged");
    RC_ASSERT(before == after);
  });
  // Verify works in the scene's own frame (reference at the origin, the object's extent as unit):
  // where the scene lies and its unit change no number it computes with, so not even the arc
  // count may change (issue 18: a cage shifted by 1e9 or scaled by 1e-9 had become undecided).
  property("an exact translation by up to 1e12 leaves verdict and arc count unchanged", 6, [] {
    const Scene scene = *generated_scenes();
    const Rational reach(mpz_class(std::to_string(*rc::gen::inRange<long>(1, 1000001)) + "000000"));
    const Point2 t{reach * *rc::gen::inRange(-1000, 1001) / 1000,
                   reach * *rc::gen::inRange(-1000, 1001) / 997};
    const VerifyReport before = check(scene);
    const VerifyReport after = check(rigidly_moved(scene, identity_rotation(), t));
    RC_CLASSIFY(before.verdict == Verdict::Caged, "caged");
    RC_ASSERT(before.verdict == after.verdict);
    RC_ASSERT(before.arcs == after.arcs);
  });
  property("a scaling by 1e-9 to 1e9 leaves verdict and arc count unchanged", 6, [] {
    const Scene scene = *generated_scenes();
    const int exponent = *rc::gen::inRange(-9, 10);
    mpz_class ten;
    mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(exponent)));
    const Rational factor = test::fraction(*rc::gen::inRange(1, 40), *rc::gen::inRange(1, 12));
    const Rational k = factor * (exponent >= 0 ? Rational(ten) : Rational(mpz_class(1), ten));
    const VerifyReport before = check(scene);
    const VerifyReport after = check(scaled(scene, k));
    RC_CLASSIFY(before.verdict == Verdict::Caged, "caged");
    RC_ASSERT(before.verdict == after.verdict);
    RC_ASSERT(before.arcs == after.arcs);
  });
  property("robot order and polygon orientation change nothing", 6, [] {
    const Scene scene = *generated_scenes();
    const Scene other = reordered(scene, *rc::gen::arbitrary<std::uint64_t>());
    const Verdict before = check(scene).verdict;
    RC_PRE(decided(before));
    const Verdict after = check(other).verdict;
    RC_PRE(decided(after));
    RC_CLASSIFY(before == Verdict::Caged, "caged");
    RC_ASSERT(before == after);
  });
}

TEST_CASE("properties: monotonicity in the robots", "[property][monotonicity]") {
  property(
      "adding a robot never frees a caged object", 6,
      [] {
        const Scene scene = *generated_scenes();
        Scene more = scene;
        const double angle = *rc::gen::inRange(0, 360) * M_PI / 180;
        const double distance = *rc::gen::inRange(100, 450) / 100.0;  // mostly outside the object
        more.robots.push_back(Robot{
            Point2{
                scene.reference.x + Rational(std::round(100 * distance * std::cos(angle)) / 100),
                scene.reference.y + Rational(std::round(100 * distance * std::sin(angle)) / 100)},
            test::fraction(*rc::gen::inRange(5, 60), 100)});
        RC_PRE(proves_closure(check(scene).verdict));
        const Verdict after =
            check(more).verdict;  // invalid when the new robot overlaps the object
        RC_CLASSIFY(after == Verdict::Invalid, "new robot overlaps");
        RC_ASSERT(after != Verdict::Escapes);
      },
      100);  // cages are one scene in eight, fewer at a low arc limit (the sanitizer run)
  property(
      "growing a robot never frees a caged object", 6,
      [] {
        const Scene scene = *generated_scenes();
        Scene grown = scene;
        const std::size_t i = *rc::gen::inRange<std::size_t>(0, scene.robots.size());
        grown.robots[i].radius += test::fraction(*rc::gen::inRange(1, 30), 100);
        RC_PRE(proves_closure(check(scene).verdict));
        const Verdict after = check(grown).verdict;
        RC_CLASSIFY(after == Verdict::Invalid, "grown robot overlaps");
        RC_ASSERT(after != Verdict::Escapes);
      },
      100);  // cages are one scene in eight, fewer at a low arc limit (the sanitizer run)
  property("removing a robot never cages an escaping object", 6, [] {
    const Scene scene = *generated_scenes();
    RC_PRE(scene.robots.size() >= 2);
    Scene fewer = scene;
    fewer.robots.erase(fewer.robots.begin() +
                       static_cast<long>(*rc::gen::inRange<std::size_t>(0, scene.robots.size())));
    RC_PRE(check(scene).verdict == Verdict::Escapes);
    RC_ASSERT(!proves_closure(check(fewer).verdict));
  });
}

TEST_CASE("properties: soundness cross-checks", "[property][soundness]") {
  property("every escape witness passes the validator, and fails it when nudged into a robot", 8,
           [] {
             const Scene scene = *generated_scenes();
             const VerifyReport r = check(scene);
             RC_PRE(r.verdict == Verdict::Escapes);
             RC_ASSERT(r.witness.has_value());
             RC_ASSERT(validate_witness(scene, *r.witness, scene.threshold).valid);
             // Put a robot's centre just inside the object at the last pose: that pose collides.
             EscapeWitness bad = *r.witness;
             WitnessPose& last = bad.poses.back();
             const Point2 a = interior_offset(scene);
             const Rational& c = last.rotation.cos;
             const Rational& s = last.rotation.sin;
             const Point2& centre =
                 scene.robots[*rc::gen::inRange<std::size_t>(0, scene.robots.size())].center;
             last.position = Point2{centre.x - (c * a.x - s * a.y), centre.y - (s * a.x + c * a.y)};
             RC_ASSERT(!validate_witness(scene, bad, scene.threshold).valid);
           });
  property(
      "a cage bounds the displacement, and a threshold beyond the bound keeps it", 8,
      [] {
        const Scene scene = *generated_scenes();
        const VerifyReport r = check(scene);
        RC_PRE(r.verdict == Verdict::Caged);
        RC_ASSERT(r.cage.value().max_displacement_lower <= r.cage.value().max_displacement_upper);
        RC_ASSERT(r.cage.value().orientation_min <= 0.0);
        RC_ASSERT(r.cage.value().orientation_max >= 0.0);
        Scene with_threshold = scene;
        with_threshold.threshold =
            Rational(r.cage.value().max_displacement_upper) + Rational(1, 100);
        RC_ASSERT(check(with_threshold).verdict != Verdict::Escapes);
        // And the slice at the file's pose cannot be unbounded: the object does not even translate
        // out.
        const SliceReport start = compute_slice(scene, identity_rotation());
        RC_ASSERT(start.bounded != Knowledge::No);
      },
      100);  // cages are one scene in eight, fewer at a low arc limit (the sanitizer run)
  property(
      "tightened bounds bracket what the proof's own bracket, and a threshold below the proven "
      "displacement is never caged",
      5,
      [] {
        const Scene scene = *generated_scenes();
        const VerifyReport loose = check(scene);
        RC_PRE(loose.verdict == Verdict::Caged);
        const VerifyReport tight = check(scene, true, 0.05);
        RC_ASSERT(tight.verdict == Verdict::Caged);
        const CageBounds& t = tight.cage.value();
        const CageBounds& l = loose.cage.value();
        RC_ASSERT(t.max_displacement_lower <= t.max_displacement_upper);
        RC_ASSERT(t.max_displacement_lower <= l.max_displacement_upper);
        RC_ASSERT(l.max_displacement_lower <= t.max_displacement_upper);
        RC_ASSERT(t.orientations_lower.has_value() || !t.bounds_note.empty());
        if (const auto& reached = t.orientations_lower) {
          // What is proven reachable lies within both outer bounds.
          for (const CageBounds* outer : {&t, &l}) {
            if (outer->full_turn) continue;
            RC_ASSERT(!reached->full_turn);
            RC_ASSERT(reached->min >= outer->orientation_min);
            RC_ASSERT(reached->max <= outer->orientation_max);
          }
        }
        // The object reaches the lower bound, so with a threshold just below it it escapes:
        // verify may fail to prove that (undecided), never call it caged.
        if (t.max_displacement_lower > 0) {
          Scene below = scene;
          below.threshold = Rational(t.max_displacement_lower) * Rational(999, 1000);
          RC_ASSERT(check(below).verdict != Verdict::Caged);
        }
      },
      100);
  property(
      "the cage window proves only cages that whole slices prove too", 8,
      [] {
        const Scene scene = *generated_scenes();
        const VerifyReport windowed = check(scene, true);
        RC_PRE(windowed.verdict == Verdict::Caged);
        const VerifyReport whole = check(scene, false);
        RC_ASSERT(whole.verdict != Verdict::Escapes);
        // Both bound the same displacement from above; neither bound may undercut the other's lower
        // one.
        if (whole.verdict == Verdict::Caged) {
          RC_ASSERT(windowed.cage.value().max_displacement_upper >=
                    whole.cage.value().max_displacement_lower);
          RC_ASSERT(whole.cage.value().max_displacement_upper >=
                    windowed.cage.value().max_displacement_lower);
        }
      },
      100);
}
