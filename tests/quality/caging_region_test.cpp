// Robot K's certified caging region (lib/src/quality/caging_region.*, docs/theory.md, "Caging
// region of one robot"): every cell is proven as a whole, so every placement in a caged cell must
// verify caged, in an escaping cell escaping, in an overlapping cell invalid — checked against
// exact membership (verify with the robot moved there) — and where the region is known in closed
// form its cells must lie on the right side of it.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/caging_region.hpp>
#include <cagecheck/scene/generate.hpp>

#include "geometry/exact_bounds.hpp"
#include "geometry/rectangle_union.hpp"
#include "support/data_scene.hpp"
#include "support/fraction.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace cagecheck;
using cagecheck::test::fraction;

namespace {

Scene annulus() {
  return parse_scene(
      "object:\n  vertices: [[-2, -2], [2, -2], [2, 2], [-2, 2]]\n"
      "  holes: [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]\n"
      "robots:\n  - {center: [0, 0], radius: \"1/2\"}\nthreshold: \"3/4\"\n",
      "annulus.yaml");
}

RegionOptions options(std::size_t robot, RegionBox box, Rational resolution) {
  RegionOptions o;
  o.robot = robot;
  o.box = box;
  o.resolution = resolution;
  o.verify.max_arcs = 512;
  o.verify.time_limit = 1e6;  // the arc limit bounds each verify: answers independent of the load
  return o;
}

Rational squared(const Rational& x) {
  return x * x;
}

// The least and the largest squared distance of a cell's points from (cx, cy).
std::pair<Rational, Rational> squared_reach(const RegionBox& b, const Point2& c) {
  const auto clamp = [](const Rational& v, const Rational& lo, const Rational& hi) {
    return v < lo ? lo : v > hi ? hi : v;
  };
  const Rational nx = clamp(c.x, b.x0, b.x1) - c.x, ny = clamp(c.y, b.y0, b.y1) - c.y;
  const Rational fx = std::max(abs(b.x0 - c.x), abs(b.x1 - c.x));
  const Rational fy = std::max(abs(b.y0 - c.y), abs(b.y1 - c.y));
  return {nx * nx + ny * ny, fx * fx + fy * fy};
}

// Placements drawn in the report's cells of each class, robot K moved there with its own radius,
// verified: the class must be what verify says.
void check_against_verify(const Scene& scene, const RegionReport& r, int per_class, unsigned seed) {
  std::mt19937 random(seed);
  VerifyOptions v;
  v.max_arcs = 2048;
  v.time_limit = 1e6;
  for (const RegionClass kind : {RegionClass::Caged, RegionClass::Escapes, RegionClass::Overlaps}) {
    std::vector<const RegionCell*> of_kind;
    for (const RegionCell& c : r.cells) {
      if (c.kind == kind) of_kind.push_back(&c);
    }
    for (int n = 0; n < per_class && !of_kind.empty(); ++n) {
      const RegionCell& c = *of_kind[random() % of_kind.size()];
      // A corner, the middle, or a point on a 1/7 grid of the cell: the proof covers all of them.
      const Rational u = fraction(static_cast<long>(random() % 8), 7);
      const Rational w = fraction(static_cast<long>(random() % 8), 7);
      const Point2 p{c.box.x0 + (c.box.x1 - c.box.x0) * std::min(u, Rational(1)),
                     c.box.y0 + (c.box.y1 - c.box.y0) * std::min(w, Rational(1))};
      const Scene moved = with_robot_at(scene, r.robot, p, scene.robots[r.robot].radius);
      const Verdict got = verify(moved, v).verdict;
      INFO(region_class_name(kind) << " cell, robot at (" << to_double(p.x) << ", "
                                   << to_double(p.y) << "): verify says " << verdict_name(got));
      if (kind == RegionClass::Caged) CHECK(proves_closure(got));
      if (kind == RegionClass::Escapes) CHECK(got == Verdict::Escapes);
      if (kind == RegionClass::Overlaps) CHECK(got == Verdict::Invalid);
    }
  }
}

// The annulus's region at `resolution`: the cells on the right side of the closed-form disc.
RegionReport check_annulus(const RegionBox& box, const Rational& resolution) {
  const Scene scene = annulus();
  const RegionReport r = caging_region(scene, options(0, box, resolution));
  const Rational k_low = Rational(3, 4) - detail::sqrt_upper(Rational(1, 2));
  const Rational k_high = Rational(3, 4) - detail::sqrt_lower(Rational(1, 2));
  const Point2 origin{0, 0};
  std::size_t caged = 0, escaping = 0;
  for (const RegionCell& c : r.cells) {
    const auto [nearest, farthest] = squared_reach(c.box, origin);
    if (c.kind == RegionClass::Caged) {
      ++caged;
      CHECK(farthest <= squared(k_high));  // every placement of it is in the disc
    }
    if (c.kind == RegionClass::Escapes) {
      ++escaping;
      CHECK(nearest >= squared(k_low));  // none is
    }
    if (c.kind == RegionClass::Overlaps) {
      // Every placement overlaps the plate: nearer than 1/2 to a wall of the 2x2 hole.
      const Rational inner = Rational(1, 2);
      CHECK((c.box.x0 >= 1 - inner || c.box.x1 <= -1 + inner || c.box.y0 >= 1 - inner ||
             c.box.y1 <= -1 + inner));
    }
  }
  CHECK(caged > 0);
  CHECK(escaping > 0);
  CHECK(r.without == Verdict::Escapes);
  CHECK(r.area(RegionClass::Caged) + r.area(RegionClass::Escapes) + r.area(RegionClass::Overlaps) +
            r.area(RegionClass::Undecided) ==
        Approx(to_double((box.x1 - box.x0) * (box.y1 - box.y0))));
  return r;
}

RegionClass class_at(const RegionReport& r, const Point2& p) {
  for (const RegionCell& c : r.cells) {
    if (c.box.x0 <= p.x && p.x <= c.box.x1 && c.box.y0 <= p.y && p.y <= c.box.y1) return c.kind;
  }
  return RegionClass::Undecided;
}

}  // namespace

TEST_CASE("a robot in a spinning annulus's hole cages it within a disc known in closed form",
          "[region][slow]") {
  // The plate spins about the robot; with the robot at offset c from the hole's centre its
  // reference point reaches |c| + sqrt 2 / 2, so with threshold 3/4 the caging region is the disc
  // |c| <= 3/4 - sqrt 2 / 2 = 0.0429 (docs/cli.md, margin's hand-checked cases).
  // A box of side 1/2 whose finest cells (1/64) have the hole's centre as the middle of one.
  const Rational lo = fraction(-33, 128), hi = fraction(31, 128);
  const RegionReport r = check_annulus(RegionBox{lo, lo, hi, hi}, fraction(1, 64));
  CHECK(class_at(r, Point2{fraction(1, 200), fraction(1, 300)}) == RegionClass::Caged);
  check_against_verify(annulus(), r, 3, 1);
}

TEST_CASE("the annulus's whole hole: overlaps at the walls, escapes beyond the disc",
          "[region][slow]") {
  const RegionReport r = check_annulus(RegionBox{-1, -1, 1, 1}, fraction(1, 64));
  for (const Point2& p : {Point2{fraction(1, 8), 0}, Point2{0, fraction(-1, 8)},
                          Point2{fraction(1, 11), fraction(1, 11)}})
    CHECK(class_at(r, p) == RegionClass::Escapes);
  check_against_verify(annulus(), r, 6, 3);
}

TEST_CASE("a robot of the ring of four may move within the cage's margin and stay caging",
          "[region]") {
  // The square in a ring of four unit robots at 5/2 has margin 2 - 5/4 sqrt 2 = 0.2322: robot 0
  // alone moved by less keeps it caged, so no escaping cell comes that near its place.
  const Scene scene = test::data_scene("examples/square-ring-of-four.yaml");
  const RegionReport r = caging_region(
      scene, options(0, RegionBox{fraction(3, 2), -1, fraction(7, 2), 1}, fraction(1, 8)));
  const Point2 place = scene.robots[0].center;
  const Rational margin = Rational(2) - Rational(5, 4) * detail::sqrt_upper(Rational(2));
  // The decentralized map on the same cells: its areas are its cells' (the test at their
  // centres), and it says closed at the robot's own place, where the cage holds.
  RegionOptions with_map =
      options(0, RegionBox{fraction(3, 2), -1, fraction(7, 2), 1}, fraction(1, 8));
  with_map.decentral = DecentralOptions{};
  const RegionReport mapped = caging_region(scene, with_map);
  REQUIRE(mapped.decentral);
  REQUIRE(mapped.decentral->closed.size() == mapped.cells.size());
  double closed = 0;
  for (std::size_t i = 0; i < mapped.cells.size(); ++i) {
    const RegionBox& b = mapped.cells[i].box;
    if (mapped.decentral->closed[i]) closed += to_double((b.x1 - b.x0) * (b.y1 - b.y0));
  }
  CHECK(closed == Approx(mapped.decentral->closed_area));
  CHECK(mapped.decentral->closed_area > 0);
  CHECK(decentralized_test(scene).closed);
  bool caged_at_place = false;
  for (const RegionCell& c : r.cells) {
    const auto [nearest, farthest] = squared_reach(c.box, place);
    if (c.kind == RegionClass::Escapes) CHECK(nearest >= squared(margin));
    if (c.kind == RegionClass::Caged && nearest == 0) caged_at_place = true;
  }
  CHECK(caged_at_place);
  check_against_verify(scene, r, 5, 2);
}

TEST_CASE("a robot of a hexagon's ring of eight cages it within the lens of its two neighbours",
          "[region]") {
  // The hexagon (width sqrt 3, turning freely inside the ring) passes between two robots of
  // radius 1/2 exactly when their discs' gap is at least its width, and every other gap of the
  // ring is 0.9 of it: robot 0 cages it exactly where it is within sqrt 3 + 1 of both neighbours
  // (robots 1 and 7) and clear of it. Caged cells lie in that closed lens, escaping cells have
  // no point in the open lens (their corners, centre and a 1/4 grid checked).
  const Scene scene = test::data_scene("examples/hexagon-ring-of-eight.yaml");
  const RegionReport r = caging_region(
      scene, options(0, RegionBox{fraction(3, 2), fraction(-5, 4), fraction(9, 2), fraction(7, 4)},
                     fraction(3, 16)));
  const Point2 n1 = scene.robots[1].center, n7 = scene.robots[7].center;
  const Rational reach_high = squared(1 + detail::sqrt_upper(Rational(3)));
  const Rational reach_low = squared(1 + detail::sqrt_lower(Rational(3)));
  const auto d2 = [](const Point2& a, const Point2& b) -> Rational {
    return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
  };
  int caged = 0, escaping = 0;
  for (const RegionCell& c : r.cells) {
    if (c.kind == RegionClass::Caged) {
      ++caged;
      CHECK(squared_reach(c.box, n1).second <= reach_high);
      CHECK(squared_reach(c.box, n7).second <= reach_high);
    }
    if (c.kind != RegionClass::Escapes) continue;
    ++escaping;
    for (int i = 0; i <= 4; ++i) {
      for (int j = 0; j <= 4; ++j) {
        const Point2 p{c.box.x0 + (c.box.x1 - c.box.x0) * fraction(i, 4),
                       c.box.y0 + (c.box.y1 - c.box.y0) * fraction(j, 4)};
        INFO("escaping cell's point (" << to_double(p.x) << ", " << to_double(p.y) << ")");
        CHECK_FALSE((d2(p, n1) < reach_low && d2(p, n7) < reach_low));
      }
    }
  }
  CHECK(caged > 0);
  CHECK(escaping > 0);
  CHECK(class_at(r, scene.robots[0].center) == RegionClass::Caged);
}

TEST_CASE("once the budget is spent a cell is undecided at once, in any process", "[region]") {
  // RegionRun::classify looks at the budget before each cell (a worker's too): no verify after
  // it, the cell undecided with the budget as its reason, the report's note saying so.
  const Scene scene = test::data_scene("examples/square-ring-of-four.yaml");
  RegionOptions o = options(0, RegionBox{fraction(3, 2), -1, fraction(7, 2), 1}, fraction(1, 8));
  o.time_budget = 1e-9;
  RegionRun run(scene, o);
  const std::vector<RegionCellTask> level = run.next_level();
  REQUIRE(level.size() == 1);
  const RegionCellOutcome outcome = run.classify(level[0]);
  CHECK_FALSE(outcome.split);
  CHECK(outcome.kind == RegionClass::Undecided);
  CHECK(outcome.reason == kBudgetReason);
  CHECK(outcome.verifies == 0);
  run.record(level[0], outcome);
  CHECK(run.next_level().empty());
  const RegionReport r = run.finish();
  CHECK(r.note == kBudgetNote);
  REQUIRE(r.cells.size() == 1);
  CHECK(r.cells[0].reason == kBudgetReason);
}

TEST_CASE("outside the default box every placement answers as the scene without the robot",
          "[region]") {
  // Robot 0 of the ring of four far out (beyond the default box's half-side): the object
  // escapes, as it does without robot 0.
  const Scene scene = test::data_scene("examples/square-ring-of-four.yaml");
  RegionOptions o = options(0, RegionBox{fraction(3, 2), -1, fraction(7, 2), 1}, fraction(1, 4));
  const RegionReport r = caging_region(scene, o);
  REQUIRE(r.without == Verdict::Escapes);
  const Rational beyond = r.default_box.x1 + 1;
  for (const Point2& p :
       {Point2{beyond, 0}, Point2{0, r.default_box.y0 - 1}, Point2{beyond, beyond}}) {
    VerifyOptions v;
    v.max_arcs = 1024;
    CHECK(verify(with_robot_at(scene, 0, p, scene.robots[0].radius), v).verdict ==
          Verdict::Escapes);
  }
}

TEST_CASE("region refuses a robot it does not have, a box without area, a resolution of 0",
          "[region]") {
  const Scene scene = test::data_scene("examples/square-ring-of-four.yaml");
  RegionOptions o;
  o.robot = 4;
  CHECK_THROWS_AS(caging_region(scene, o), std::invalid_argument);
  o.robot = 0;
  o.box = RegionBox{1, 1, 1, 2};
  CHECK_THROWS_AS(caging_region(scene, o), std::invalid_argument);
  o.box.reset();
  o.resolution = Rational(0);
  CHECK_THROWS_AS(caging_region(scene, o), std::invalid_argument);
}

TEST_CASE("cells of one class merge into polygons with holes, exactly", "[region]") {
  using detail::Rectangle;
  // A 3x3 block of unit squares without its middle: one polygon with one hole.
  std::vector<Rectangle> ring;
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) {
      if (x != 1 || y != 1) ring.push_back(Rectangle{x, y, x + 1, y + 1});
    }
  }
  const auto merged = detail::rectangle_union(ring);
  REQUIRE(merged.size() == 1);
  CHECK(merged[0].outer.size() == 4);
  REQUIRE(merged[0].holes.size() == 1);
  CHECK(merged[0].holes[0].size() == 4);
  CHECK(detail::boundary_length(merged) == Approx(16));
  // Two squares touching at a corner: two polygons, each a square. Cells of other sizes along
  // one side: their corners on a straight run are no vertices.
  const auto corner = detail::rectangle_union({Rectangle{0, 0, 1, 1}, Rectangle{1, 1, 2, 2}});
  REQUIRE(corner.size() == 2);
  CHECK(corner[0].outer.size() == 4);
  CHECK(corner[1].outer.size() == 4);
  const auto mixed = detail::rectangle_union(
      {Rectangle{0, 0, 2, 2}, Rectangle{2, 0, 3, 1}, Rectangle{2, 1, 3, 2}});
  REQUIRE(mixed.size() == 1);
  CHECK(mixed[0].outer.size() == 4);
  CHECK(mixed[0].holes.empty());
}

TEST_CASE("the decentralized map says where the fast test claims closures that do not hold",
          "[region][slow]") {
  // data/crosscheck/false-closure-nonconvex-seed1-211.yaml: robot 3 placed in the notch of the
  // object, the decentralized test says closed, and the object escapes.
  const Scene scene = test::data_scene("crosscheck/false-closure-nonconvex-seed1-211.yaml");
  RegionOptions o = options(3, RegionBox{0, fraction(-5, 2), fraction(5, 2), 0}, fraction(1, 4));
  o.decentral = DecentralOptions{};
  const RegionReport r = caging_region(scene, o);
  REQUIRE(r.decentral);
  const DecentralMap& map = *r.decentral;
  REQUIRE(map.closed.size() == r.cells.size());
  CHECK(map.false_closure_area > 0);
  CHECK(map.false_closure_area <= map.closed_area);
  double measured = 0;
  int checked = 0;
  const NeighbourPairTest test(scene, map.options);
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const RegionCell& c = r.cells[i];
    if (!(map.closed[i] && c.kind == RegionClass::Escapes)) continue;
    measured += to_double((c.box.x1 - c.box.x0) * (c.box.y1 - c.box.y0));
    if (checked++ >= 4) continue;
    // The map's claim, at the cell's centre: the test closed, verify an escape.
    const Point2 centre{(c.box.x0 + c.box.x1) / 2, (c.box.y0 + c.box.y1) / 2};
    const Scene moved = with_robot_at(scene, 3, centre, scene.robots[3].radius);
    CHECK(decentralized_test(moved, test, map.options).closed);
    VerifyOptions v;
    v.max_arcs = 1024;
    v.time_limit = 1e6;
    CHECK(verify(moved, v).verdict == Verdict::Escapes);
  }
  CHECK(measured == Approx(map.false_closure_area));
  CHECK(checked > 0);
  CHECK_FALSE(r.merged_decentral("false-closure").empty());
}

TEST_CASE("property: every certified cell of generated scenes agrees with verify at its points",
          "[region][slow][property]") {
  // Issue 37: over the generator's families, the first scene (of seed 5) that robot 0 cages and
  // that escapes without it: robot 0's region in a box about its place, points drawn in cells of
  // every class and verified with the robot moved there.
  VerifyOptions quick;
  quick.max_arcs = 512;
  quick.time_limit = 1e6;
  double caged_area = 0, escapes_area = 0;
  for (const std::string family : {"ring", "star", "holed", "obstacles", "nonconvex"}) {
    std::optional<Scene> found;
    for (std::uint64_t i = 0; i < 40 && !found; ++i) {
      Scene s = generate_scene(family, 5, i);
      if (s.robots.empty() || !proves_closure(verify(s, quick).verdict)) continue;
      if (verify(with_robot_at(s, 0, {}, Rational(0)), quick).verdict == Verdict::Escapes)
        found = std::move(s);
    }
    INFO(family);
    REQUIRE(found);
    const Scene& scene = *found;
    const Robot& k = scene.robots[0];
    RegionOptions o = options(0,
                              RegionBox{k.center.x - k.radius, k.center.y - k.radius,
                                        k.center.x + k.radius, k.center.y + k.radius},
                              k.radius / 2);
    const RegionReport r = caging_region(scene, o);
    INFO(scene.name << ": " << r.cells.size() << " cells");
    CHECK(r.cells.size() > 1);
    caged_area += r.area(RegionClass::Caged);
    escapes_area += r.area(RegionClass::Escapes);
    check_against_verify(scene, r, 2, 7);
  }
  // Both proofs held somewhere: the points above checked cells of both classes.
  CHECK(caged_area > 0);
  CHECK(escapes_area > 0);
}
