// Symmetric objects (closure/object_symmetry.*, docs/theory.md "Symmetric objects"): an object a
// half or quarter turn about its reference point maps onto itself has a free space that repeats
// with that period, and verify covers one period only. The detection must be exact (a near
// symmetry is none), the turned samples exact, and verify must answer as it does over the whole
// circle, with witnesses that hold in the real scene, also across the period's end.
#include "closure/object_symmetry.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include <cmath>

#include "support/data_scene.hpp"
#include "support/fraction.hpp"

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::test::data_scene;

namespace {

Ring ring(std::initializer_list<std::pair<int, int>> points, int denominator = 1) {
  Ring out;
  for (const auto& [x, y] : points)
    out.push_back(Point2{test::fraction(x, denominator), test::fraction(y, denominator)});
  return out;
}

VerifyReport run(const Scene& scene, bool symmetry, double tolerance = 1) {
  VerifyOptions o;
  o.symmetry = symmetry;
  o.bounds_tolerance = tolerance;
  o.time_limit = 300;
  return verify(scene, o);
}

}  // namespace

TEST_CASE("symmetry is found exactly, about the reference point, holes included", "[symmetry]") {
  const Point2 origin{0, 0};
  PolygonWithHoles square{ring({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), {}};
  CHECK(symmetry_order(square, origin) == 4);
  // Another first vertex: the same ring.
  PolygonWithHoles shifted{ring({{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}), {}};
  CHECK(symmetry_order(shifted, origin) == 4);
  CHECK(symmetry_order(square, Point2{Rational(1, 10), 0}) == 1);  // not about its centre
  PolygonWithHoles bar{ring({{-2, -1}, {2, -1}, {2, 1}, {-2, 1}}), {}};
  CHECK(symmetry_order(bar, origin) == 2);
  CHECK(symmetry_order(PolygonWithHoles{ring({{0, 0}, {2, 0}, {0, 2}}), {}}, origin) == 1);
  // A collinear extra vertex on one side only: the same set, but not found (1 is always sound).
  PolygonWithHoles extra{ring({{-2, -1}, {0, -1}, {2, -1}, {2, 1}, {-2, 1}}), {}};
  CHECK(symmetry_order(extra, origin) == 1);
  // A hole must map onto a hole: one off centre breaks it, a symmetric pair keeps it.
  const Ring left = ring({{-3, -1}, {-3, 1}, {-5, 1}, {-5, -1}}, 4);  // clockwise
  const Ring right = ring({{5, -1}, {5, 1}, {3, 1}, {3, -1}}, 4);
  PolygonWithHoles one{bar.outer, {left}};
  CHECK(symmetry_order(one, origin) == 1);
  PolygonWithHoles two{bar.outer, {left, right}};
  CHECK(symmetry_order(two, origin) == 2);
  // A hexagon with rounded coordinates keeps only its exact half turn.
  CHECK(symmetry_order(hexagon_ring_scene(4, 0.97).object, origin) == 2);
  // Off by 1e-9 somewhere: no symmetry.
  PolygonWithHoles near = bar;
  near.outer[2].x += Rational(1, 1000000000);
  CHECK(symmetry_order(near, origin) == 1);
}

TEST_CASE("a sample turned by the symmetry is exact and its angle bounds hold", "[symmetry]") {
  const ExactRotation r = rotation_near(0.3, 1e-6);
  for (int k : {2, 4}) {
    for (long turns : {-3L, -1L, 1L, 2L, 5L}) {
      const ExactRotation t = turned_by_symmetry(r, k, turns);
      CHECK(t.cos * t.cos + t.sin * t.sin == 1);
      const double angle = 0.3 + static_cast<double>(turns) * 2 * M_PI / k;
      // The true angle, within rotation_near's tolerance of 0.3 plus the turns, lies in the bounds
      // (which hold r's bounds shifted), and cos and sin are those of that angle.
      CHECK(t.angle_lower <= r.angle_upper + static_cast<double>(turns) * 2 * M_PI / k);
      CHECK(t.angle_lower < angle + 1e-6);
      CHECK(t.angle_upper > angle - 1e-6);
      CHECK(std::abs(to_double(t.cos) - std::cos(angle)) < 2e-6);
      CHECK(std::abs(to_double(t.sin) - std::sin(angle)) < 2e-6);
    }
  }
  // A full period's worth of turns is the rotation itself.
  const ExactRotation q = turned_by_symmetry(r, 4, 4);
  CHECK(q.cos == r.cos);
  CHECK(q.sin == r.sin);
}

TEST_CASE("verify over one period answers as over the whole circle", "[symmetry][verify]") {
  struct Case {
    const char* name;
    Scene scene;
    int symmetry;
  };
  const std::vector<Case> cases = {
      {"fig. 11", data_scene("paper/fig11-four-robots-closed.yaml"), 2},
      {"bar", data_scene("examples/bar-rotation-bounded.yaml"), 2},
      {"square ring", data_scene("examples/square-ring-of-four.yaml"), 4},
      {"hexagon ring", hexagon_ring_scene(8, 0.97), 2},
      {"contact bar", data_scene("regression/contact-bar-must-rotate.yaml"), 2},
      {"mirrored contact bar", data_scene("regression/contact-bar-mirrored-turns-clockwise.yaml"),
       2},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const VerifyReport folded = run(c.scene, true);
    const VerifyReport whole = run(c.scene, false);
    CHECK(folded.symmetry == c.symmetry);
    CHECK(whole.symmetry == 1);
    REQUIRE(folded.verdict == whole.verdict);
    if (folded.verdict == Verdict::Escapes) {
      REQUIRE(folded.witness);
      CHECK(validate_witness(c.scene, *folded.witness, std::nullopt).valid);
    }
    if (folded.verdict == Verdict::Caged) {
      // Each an upper bound of the same truth: the reachable orientations lie in both.
      const CageBounds& f = *folded.cage;
      const CageBounds& w = *whole.cage;
      CHECK(f.full_turn == w.full_turn);
      if (!f.full_turn) {
        CHECK(f.orientation_min < 0);
        CHECK(f.orientation_max > 0);
        CHECK(f.orientation_max <= 2 * M_PI / c.symmetry);
      }
      // The pictures' arcs cover the whole circle, one copy of the period's arcs per turn.
      REQUIRE(folded.arc_spans.size() == folded.arcs * static_cast<std::size_t>(c.symmetry));
      CHECK(folded.arc_spans.front().lo == 0);
      CHECK(folded.arc_spans.back().hi >= 2 * M_PI);
      CHECK(folded.arc_spans.back().hi < 2 * M_PI + 1e-9);
      for (const ArcSpan& s : folded.arc_spans) {
        // Reached only inside the orientation range (below 0: one turn down).
        if (s.reached && !f.full_turn)
          CHECK(
              (s.hi <= f.orientation_max + 1e-12 || s.lo - 2 * M_PI >= f.orientation_min - 1e-12));
        CHECK(std::abs(std::atan2(to_double(s.sample.sin), to_double(s.sample.cos)) -
                       std::remainder(0.5 * (s.lo + s.hi), 2 * M_PI)) < 0.5 * (s.hi - s.lo));
      }
    }
  }
}

TEST_CASE("an escape across the end of the period holds in the real scene",
          "[symmetry][verify][witness]") {
  // The mirrored bar escapes by turning clockwise: from theta = 0 into the last arc of [0, pi],
  // whose samples the witness must carry turned back by pi.
  const Scene scene = data_scene("regression/contact-bar-mirrored-turns-clockwise.yaml");
  const VerifyReport r = run(scene, true);
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.symmetry == 2);
  REQUIRE(r.arcs > 0);  // through the inner graph, not a shortcut
  REQUIRE(r.witness);
  double lowest = 0;
  for (const WitnessPose& p : r.witness->poses) {
    lowest = std::min(lowest, p.theta);
    // Each pose's exact rotation is the one its angle label names.
    CHECK(std::abs(to_double(p.rotation.cos) - std::cos(p.theta)) < 1e-6);
    CHECK(std::abs(to_double(p.rotation.sin) - std::sin(p.theta)) < 1e-6);
  }
  CHECK(lowest < -0.5);
  CHECK(validate_witness(scene, *r.witness, std::nullopt).valid);
}

TEST_CASE("tightened bounds over one period bracket the same truth", "[symmetry][bounds]") {
  const Scene bar = data_scene("examples/bar-rotation-bounded.yaml");
  const VerifyReport folded = run(bar, true, 0.05);
  const VerifyReport whole = run(bar, false, 0.05);
  REQUIRE(folded.verdict == Verdict::Caged);
  REQUIRE(whole.verdict == Verdict::Caged);
  const CageBounds& f = *folded.cage;
  const CageBounds& w = *whole.cage;
  REQUIRE(f.orientations_lower);
  REQUIRE(w.orientations_lower);
  // What one proves reachable, the other's outer bound must hold, both ways.
  CHECK(f.orientations_lower->max <= w.orientation_max);
  CHECK(f.orientations_lower->min >= w.orientation_min);
  CHECK(w.orientations_lower->max <= f.orientation_max);
  CHECK(w.orientations_lower->min >= f.orientation_min);
  CHECK(f.max_displacement_lower <= w.max_displacement_upper);
  CHECK(w.max_displacement_lower <= f.max_displacement_upper);
}

TEST_CASE("a ceiling keeps the period: it bounds the reference point, which turning leaves",
          "[symmetry]") {
  // The bar can rise 0.14 at most: a ceiling below that changes nothing, one through the start
  // cuts the cage's room; either way one period answers as the whole circle.
  const Scene bar = data_scene("examples/bar-rotation-bounded.yaml");
  for (const Rational& level : {Rational(1, 20), Rational(1)}) {
    VerifyOptions o;
    o.ceiling = Ceiling{Point2{0, 1}, level};
    o.time_limit = 300;
    const VerifyReport folded = verify(bar, o);
    o.symmetry = false;
    const VerifyReport whole = verify(bar, o);
    CHECK(folded.symmetry == 2);
    CHECK(folded.verdict == whole.verdict);
    CHECK(folded.verdict == Verdict::Caged);
  }
}

TEST_CASE("a symmetric object that reaches every arc of its period need not turn a full circle",
          "[symmetry][bounds]") {
  // A plate symmetric under a half turn, a robot in one of its two holes, a peg beside the robot
  // (docs/theory.md, "Orientations reached: the lift"): the plate swings about the robot to
  // about 162 degrees either way, so the two swings cover every arc of [0, pi]; at 180 degrees
  // the robot would have to be in the other hole.
  const Scene plate = data_scene("regression/two-hole-plate-turns-short-of-a-turn.yaml");
  for (const double tolerance : {1.0, 0.05}) {
    const VerifyReport r = run(plate, true, tolerance);
    REQUIRE(r.verdict == Verdict::Caged);
    REQUIRE(r.symmetry == 2);
    const CageBounds& c = *r.cage;
    CHECK(c.full_period);
    CHECK_FALSE(c.full_turn);
    // The outer bound: short of the half turn either way, past a quarter turn.
    CHECK(c.orientation_max < M_PI);
    CHECK(c.orientation_min > -M_PI);
    CHECK(c.orientation_max > M_PI / 2);
    CHECK(c.orientation_min < -M_PI / 2);
    // The whole circle's arcs bound the same real orientations from outside.
    const VerifyReport whole = run(plate, false, tolerance);
    REQUIRE(whole.verdict == Verdict::Caged);
    CHECK_FALSE(whole.cage->full_turn);
    // Tightened, the inner graph proves the plate turns past a quarter turn either way: every
    // orientation of the arcs it reaches, lifted, is reachable.
    REQUIRE(c.orientations_lower.has_value() == (tolerance < 1));
    if (c.orientations_lower) {
      CHECK(c.orientations_lower->full_period);
      CHECK(c.orientations_lower->min < -M_PI / 2);
      CHECK_FALSE(c.orientations_lower->full_turn);
      CHECK(c.orientations_lower->max > M_PI / 2);
      CHECK(c.orientations_lower->max <= whole.cage->orientation_max);
      CHECK(c.orientations_lower->min >= whole.cage->orientation_min);
    }
    // Copies of the arcs in the pictures: the half turn's second copy is reached only in part.
    std::size_t reached = 0;
    for (const ArcSpan& a : r.arc_spans) reached += a.reached;
    CHECK(reached < r.arc_spans.size());
  }
}
