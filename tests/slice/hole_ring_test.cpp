// The plate around a hole (slice/hole_ring.hpp, docs/theory.md "A robot in a hole"): every robot
// centre of the ring region, placed by the arc's sample, is covered at every orientation of the
// arc, by the penetration test (plain rationals, no arrangement) — at random points of the
// region and just inside each of its edges, on hand-made plates with the reference point at
// the hole's centre and off it; the region is built only for one convex hole in a convex plate;
// and a robot held in a hole by a threshold a ten-thousandth above its reach is decided at both
// sides of it (the cores of the plate's pieces needed arcs as fine as that margin).
#include "slice/hole_ring.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"
#include "scene/penetration.hpp"
#include "slice/slice_builder.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <algorithm>
#include <cmath>
#include <random>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

Scene plate(const std::string& body, const std::string& reference, const std::string& robot,
            const std::string& threshold = "") {
  return parse_scene("object:\n" + body + "  reference: " + reference + "\nrobots: [" + robot +
                         "]\n" + (threshold.empty() ? "" : "threshold: " + threshold + "\n"),
                     "plate.yaml");
}

bool in_convex(const Ring& ring, const Point2& p) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (geom::orientation(ring[i], ring[(i + 1) % ring.size()], p) <= 0) return false;
  }
  return true;
}

// A millionth of each edge's length to its left (the region's side of a counter-clockwise
// outer ring) or right (outside a counter-clockwise hole).
std::vector<Point2> beside_edges(const Ring& ring, bool left) {
  std::vector<Point2> out;
  const Rational side = left ? Rational(1, 1000000) : Rational(-1, 1000000);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    for (const Rational& t : {Rational(1, 7), Rational(1, 2), Rational(6, 7)}) {
      const Point2 m{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      out.push_back(Point2{m.x - side * (b.y - a.y), m.y + side * (b.x - a.x)});
    }
  }
  return out;
}

// Checks the ring regions of random arcs; returns how many (point, orientation) pairs were
// found covered, failing at the first that is not.
long check_rings(const Scene& scene, int arcs, std::mt19937_64& random) {
  const SliceBuilder builder(scene);
  const PolygonWithHoles body = geom::body_frame(scene.object, scene.reference);
  REQUIRE(convex_with_convex_holes(body));
  const Robot& robot = scene.robots.front();
  long covered = 0;
  for (int k = 0; k < arcs; ++k) {
    const int level = std::uniform_int_distribution<int>(3, 12)(random);
    const double width = 2 * M_PI / std::ldexp(1.0, level);
    const double lo = std::uniform_real_distribution<double>(0, 2 * M_PI - width)(random);
    const double hi = lo + width;
    const ExactRotation sample = rotation_near(lo + width / 2, width / 64);
    const double delta = std::max(hi - sample.angle_lower, sample.angle_upper - lo) + 1e-12;
    const ExactRotation spread = rotation_near(delta * (1 + 1e-6), delta * 1e-7);
    if (!(spread.angle_lower >= delta && spread.angle_upper <= kMaxCoreSpread)) continue;
    const auto ring = hole_ring(body, robot.radius, spread);
    if (!ring) continue;
    std::vector<Point2> ys = beside_edges(ring->outer, true);
    for (const Ring& hole : ring->holes) {
      const std::vector<Point2> by_hole = beside_edges(hole, false);
      ys.insert(ys.end(), by_hole.begin(), by_hole.end());
    }
    Rational reach = 0;
    for (const Point2& v : ring->outer) reach = std::max(reach, Rational(abs(v.x) + abs(v.y)));
    std::uniform_int_distribution<long> unit(-1000003, 1000003);
    for (int i = 0; i < 60; ++i) {
      const Point2 y{reach * Rational(unit(random), 1000003),
                     reach * Rational(unit(random), 1000003)};
      const bool in_a_hole = std::any_of(
          ring->holes.begin(), ring->holes.end(),
          [&](const Ring& h) { return geom::side_of_ring(y, h) != geom::Side::Outside; });
      if (in_convex(ring->outer, y) && !in_a_hole) ys.push_back(y);
    }
    for (const Point2& y : ys) {
      // x = c - R(sample) y: the robot's centre at y in the body frame at the sample.
      const Point2 turned{sample.cos * y.x - sample.sin * y.y, sample.sin * y.x + sample.cos * y.y};
      const Point2 x{robot.center.x - turned.x, robot.center.y - turned.y};
      for (const double u : {1e-3, 0.5, 1 - 1e-3}) {
        const ExactRotation theta = rotation_near(lo + u * width, width * 1e-4);
        REQUIRE(theta.angle_lower >= lo);
        REQUIRE(theta.angle_upper <= hi);
        INFO("arc [" << lo << ", " << hi << "], point (" << to_double(x.x) << ", " << to_double(x.y)
                     << ")");
        REQUIRE_FALSE(
            penetrations_at(scene, builder.body_triangles(), builder.obstacle_triangles(), theta, x)
                .empty());
        ++covered;
      }
    }
  }
  return covered;
}

const char* const kSquarePlate =
    "  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n"
    "  holes: [[[-1,-1],[-1,1],[1,1],[1,-1]]]\n";

}  // namespace

TEST_CASE("the plate around a hole is covered at every orientation of the arc", "[model]") {
  std::mt19937_64 random(38);
  // The robot at the hole's centre, the reference point there too.
  CHECK(check_rings(plate(kSquarePlate, "[0, 0]", "{center: [0, 0], radius: \"1/2\"}"), 40,
                    random) > 2000);
  // Both off the centre, the robot of another radius.
  CHECK(check_rings(plate(kSquarePlate, "[\"3/10\", \"-1/5\"]",
                          "{center: [\"1/5\", \"1/10\"], radius: \"2/5\"}"),
                    40, random) > 2000);
  // A hexagonal plate with a slanted quadrilateral hole.
  CHECK(check_rings(plate("  vertices: [[4,0],[2,3],[-2,3],[-4,0],[-2,-3],[2,-3]]\n"
                          "  holes: [[[-1,\"-1/2\"],[\"3/2\",-1],[1,\"3/2\"],[\"-3/2\",1]]]\n",
                          "[\"1/10\", 0]", "{center: [0, \"1/10\"], radius: \"3/5\"}"),
                    40, random) > 2000);
  // Two holes, the robot in one of them, too large for the small third.
  CHECK(check_rings(plate("  vertices: [[-4,-3],[4,-3],[4,3],[-4,3]]\n"
                          "  holes: [[[-3,-1],[-3,1],[-1,1],[-1,-1]], [[1,-1],[1,1],[3,1],[3,-1]],"
                          " [[\"-1/5\",2],[\"1/5\",2],[\"1/5\",\"5/2\"],[\"-1/5\",\"5/2\"]]]\n",
                          "[0, 0]", "{center: [-2, 0], radius: \"1/2\"}"),
                    40, random) > 2000);
  // The shipped example too.
  CHECK(check_rings(cagecheck::test::data_scene("examples/annulus-robot-in-hole.yaml"), 40,
                    random) > 2000);
}

TEST_CASE("the plate around its holes needs convex holes in a convex plate", "[model]") {
  const auto body = [](const std::string& text) {
    const Scene s = parse_scene(text + "robots: []\n", "body.yaml");
    return geom::body_frame(s.object, s.reference);
  };
  CHECK(convex_with_convex_holes(body(std::string("object:\n") + kSquarePlate)));
  CHECK(
      convex_with_convex_holes(body("object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n"
                                    "  holes: [[[-2,-1],[-1,-1],[-1,1],[-2,1]],"
                                    " [[1,-1],[2,-1],[2,1],[1,1]]]\n")));
  // An L-shaped hole, an L-shaped plate, no hole.
  CHECK_FALSE(
      convex_with_convex_holes(body("object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n"
                                    "  holes: [[[-1,-1],[1,-1],[1,0],[0,0],[0,1],[-1,1]]]\n")));
  CHECK_FALSE(convex_with_convex_holes(
      body("object:\n  vertices: [[-3,-3],[3,-3],[3,0],[0,0],[0,3],[-3,3]]\n"
           "  holes: [[[-2,-2],[-1,-2],[-1,-1],[-2,-1]]]\n")));
  CHECK_FALSE(
      convex_with_convex_holes(body("object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n")));
}

TEST_CASE("a robot in a hole, a ten-thousandth from its reach, decided both ways",
          "[verify][model]") {
  // The robot of radius 1/2 in the 2 x 2 hole reaches (1 - 1/2) sqrt 2 at every orientation.
  const auto held = [](const char* threshold) {
    VerifyOptions o;
    o.time_limit = 120;
    return verify(plate(kSquarePlate, "[0, 0]", "{center: [0, 0], radius: \"1/2\"}", threshold), o);
  };
  const VerifyReport caged = held("0.70717748");  // 1.0001 sqrt(1/2)
  CHECK(caged.verdict == Verdict::Caged);
  CHECK(caged.arcs <= 256);                         // 8192 arcs with the pieces' cores alone
  const VerifyReport escapes = held("0.70703606");  // 0.9999 sqrt(1/2)
  CHECK(escapes.verdict == Verdict::Escapes);
}
