// Every set the proofs use, checked against exact membership (issue 18). The outer model of an arc
// must contain the free set F(theta) of every orientation theta of the arc (a cage proof rests on
// it), the inner model must lie inside every one of them (an escape proof rests on it):
// docs/theory.md, "Over every orientation". The outer model shrinks robots, erodes obstacles,
// places rounded robot shapes and may clip everything to a window; the inner one grows robots,
// dilates obstacles and places rounded shapes too, and may keep only what lies within a window. A
// wrong piece of any of them shows here as a point that is free at some theta of the arc but
// covered in the outer slice, or free in the inner slice but covered at some theta (tried at
// random points, just inside every outer C-obstacle's edges and just outside every inner one's).
// With a spread, the outer model also holds robots at full size against the object's rotation
// core, and the inner one holds robots and obstacles against its swept hull. Membership in
// F(theta) is decided by the penetration test (plain rationals, no arrangement) at exact rotations
// whose angle is certified inside the arc.
#include "support/property_support.hpp"

#include "geometry/eroded_triangle.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"
#include "scene/penetration.hpp"
#include "slice/cover_arrangement.hpp"
#include "slice/slice_builder.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/curved_scene.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::testing::property;

namespace {

// An arc [lo, hi] with the sample and the epsilon of the Lemma of docs/theory.md, "Over every
// orientation", taken as small as the Lemma allows (rho times the largest angle to the sample): the
// strictest test of both models, since the verifier's own epsilon is at least this large.
struct Arc {
  double lo = 0, hi = 0;
  ExactRotation sample;
  Rational epsilon;
  std::optional<ExactRotation> spread;  // the outer model's rotation cores: at least delta
};

Arc make_arc(const SliceBuilder& builder, double lo, double hi) {
  Arc a{lo, hi, {}, 0, std::nullopt};
  const double width = hi - lo;
  a.sample = rotation_near(lo + 0.5 * width, std::clamp(width / 64, 1e-15, 0.1));
  double delta = std::max(hi - a.sample.angle_lower, a.sample.angle_upper - lo);
  delta = std::nextafter(delta + 1e-12, std::numeric_limits<double>::infinity());
  a.epsilon = builder.rho() * Rational(delta);
  // The spread as small as the cores' claim allows: an angle proven at least delta.
  const ExactRotation spread =
      rotation_near(delta * (1 + 1e-6), std::clamp(delta * 1e-7, 1e-15, 0.1));
  if (spread.angle_lower >= delta && spread.angle_upper <= kMaxCoreSpread) a.spread = spread;
  return a;
}

// An exact rotation whose certified angle lies in the arc, near lo + u (hi - lo).
ExactRotation rotation_in(const Arc& a, double u) {
  const double width = a.hi - a.lo;
  const double tolerance = std::clamp(width * 1e-3, 1e-15, 0.1);
  const ExactRotation r = rotation_near(a.lo + tolerance + u * (width - 2 * tolerance), tolerance);
  if (!(r.angle_lower >= a.lo && r.angle_upper <= a.hi))
    throw std::logic_error("rotation_in: outside the arc");
  return r;
}

// A random rational in [-1, 1] with a large prime denominator: sample points avoid every
// boundary of the scenes' C-obstacles.
Rational unit_random(std::mt19937_64& random) {
  constexpr long kDen = 1000003;
  return Rational(std::uniform_int_distribution<long>(-kDen, kDen)(random), kDen);
}

// Where the reference point is tried: near the start (where cages live) and across every robot's
// and obstacle's C-obstacle (within rho of it).
std::vector<Point2> sample_points(const Scene& scene, const Rational& rho, int count,
                                  std::mt19937_64& random) {
  std::vector<std::pair<Point2, Rational>> boxes{{scene.reference, 2 * rho}};
  for (const Robot& r : scene.robots) boxes.push_back({r.center, rho + r.radius});
  for (const Obstacle& o : scene.obstacles) {
    for (const Point2& v : o.vertices) boxes.push_back({v, rho});
  }
  std::vector<Point2> out;
  for (int i = 0; i < count; ++i) {
    const auto& [centre, half] = boxes[i % boxes.size()];
    out.push_back(
        Point2{centre.x + half * unit_random(random), centre.y + half * unit_random(random)});
  }
  return out;
}

// Points a millionth of an edge's length inside (`outside`: outside) the region it bounds, at the
// middle of up to `count` edges spread over `segments` (slits, with the region on both sides, are
// left out).
std::vector<Point2> near_edges(const std::vector<BoundarySegment>& segments, int count,
                               bool outside) {
  std::vector<Point2> out;
  const std::size_t step = std::max<std::size_t>(1, segments.size() / std::max(1, count));
  for (std::size_t i = 0; i < segments.size(); i += step) {
    const BoundarySegment& s = segments[i];
    if ((s.left > 0) == (s.right > 0)) continue;
    const Point2 a = to_point(s.source), b = to_point(s.target);
    const Rational side = (s.left > 0) != outside ? Rational(1, 1000000) : Rational(-1, 1000000);
    out.push_back(
        Point2{(a.x + b.x) / 2 - side * (b.y - a.y), (a.y + b.y) / 2 + side * (b.x - a.x)});
  }
  return out;
}

struct Tally {
  long outer_checked = 0;  // points free at some theta of an arc, found free in its outer slice
  long inner_checked = 0;  // points free in an inner slice, found free at thetas of its arc
};

// The containment claims for one arc and one pair of models, at `count` points and three
// orientations of the arc (its ends and one inside). Returns the first failure, described, or
// an empty string.
std::string check_arc(const Scene& scene, const SliceBuilder& builder, const Arc& arc,
                      const SliceModel& outer, const SliceModel& inner, int count,
                      std::mt19937_64& random, Tally& tally) {
  const std::vector<BoundarySegment> outer_segments = builder.segments(arc.sample, outer);
  const CoverArrangement outer_slice(outer_segments);
  const std::vector<BoundarySegment> inner_segments = builder.segments(arc.sample, inner);
  const CoverArrangement inner_slice(inner_segments);
  std::vector<ExactRotation> thetas;
  if (arc.hi > arc.lo) {
    thetas = {rotation_in(arc, 0), rotation_in(arc, 1),
              rotation_in(arc, std::uniform_real_distribution<double>(0, 1)(random))};
  } else {
    thetas = {arc.sample};  // a degenerate arc: the exact slice at its sample
  }
  std::vector<Point2> points = sample_points(scene, builder.rho(), count, random);
  // And just inside the outer C-obstacles' edges, where a region a little too large shows, and
  // just outside the inner ones', where one a little too small does.
  for (const auto& near :
       {near_edges(outer_segments, count, false), near_edges(inner_segments, count, true)})
    points.insert(points.end(), near.begin(), near.end());
  for (const Point2& p : points) {
    const bool free_outer = outer_slice.component_at(to_kernel(p)).has_value();
    // An inner model in a window claims only what lies inside the window (beyond its frame
    // lies the unbounded outside, which the verifier never reaches from the start).
    const bool in_window =
        !inner.window || (inner.window->lo.x() < to_ft(p.x) && to_ft(p.x) < inner.window->hi.x() &&
                          inner.window->lo.y() < to_ft(p.y) && to_ft(p.y) < inner.window->hi.y());
    const bool free_inner = in_window && inner_slice.component_at(to_kernel(p)).has_value();
    for (const ExactRotation& r : thetas) {
      const bool free_exact =
          penetrations_at(scene, builder.body_triangles(), builder.obstacle_triangles(), r, p)
              .empty();
      const char* problem =
          free_exact && !free_outer   ? "free at theta but covered in the outer slice"
          : free_inner && !free_exact ? "free in the inner slice but covered at theta"
                                      : nullptr;
      if (problem) {
        std::ostringstream out;
        out << problem << ": arc [" << arc.lo << ", " << arc.hi << "], epsilon "
            << to_double(arc.epsilon) << ", point (" << to_string(p.x) << ", " << to_string(p.y)
            << "), theta in [" << r.angle_lower << ", " << r.angle_upper << "], window "
            << outer.window.has_value() << ", inner window " << inner.window.has_value()
            << ", rounded " << outer.rounded_robots << ", corners " << outer.disc_vertices
            << ", core " << outer.spread.has_value() << ", swept hull " << inner.spread.has_value()
            << "\n"
            << scene_to_yaml(scene);
        return out.str();
      }
      tally.outer_checked += free_exact;
      tally.inner_checked += free_inner;
    }
  }
  return {};
}

// A box about the start, its half-width from rho / 20 to 3 rho.
Window random_box(const Scene& scene, const SliceBuilder& builder, std::mt19937_64& random) {
  const Rational half =
      builder.rho() * Rational(std::uniform_int_distribution<int>(1, 60)(random), 20);
  const KPoint p0 = to_kernel(scene.reference);
  return Window{KPoint(p0.x() - to_ft(half), p0.y() - to_ft(half)),
                KPoint(p0.x() + to_ft(half), p0.y() + to_ft(half))};
}

// Arcs from a quarter turn (epsilon far above every feature of the scenes: robots shrink away,
// thin obstacles vanish) down to 2 pi / 4096, outer and inner models with and without rounded
// robot placement, a window or not, 8 or 32 disc corners.
std::string check_scene(const Scene& scene, std::mt19937_64& random, int arcs, int points,
                        Tally& tally) {
  const SliceBuilder builder(scene);
  // The start slice: epsilon = 0 at theta = 0, exact rotation.
  std::string problem =
      check_arc(scene, builder, Arc{0, 0, identity_rotation(), 0, std::nullopt},
                SliceModel{DiscBound::Inscribed, 0, 32, {}, false},
                SliceModel{DiscBound::Circumscribed, 0, 32, {}, false}, points, random, tally);
  for (int k = 0; k < arcs && problem.empty(); ++k) {
    const int level = std::uniform_int_distribution<int>(2, 12)(random);
    const double width = 2 * M_PI / std::ldexp(1.0, level);
    const double lo = std::uniform_real_distribution<double>(0, 2 * M_PI - width)(random);
    const Arc arc = make_arc(builder, lo, lo + width);
    const int corners = random() % 2 ? 8 : 32;
    const bool rounded = random() % 2;
    SliceModel outer{DiscBound::Inscribed, arc.epsilon, corners, {}, rounded};
    // Rotation cores, as the verifier's outer models use them wherever the arc allows.
    if (random() % 4) outer.spread = arc.spread;
    // A box about the start of random size: everything outside it counts as free.
    if (random() % 2) outer.window = random_box(scene, builder, random);
    SliceModel inner{DiscBound::Circumscribed, arc.epsilon, corners, {}, rounded};
    if (random() % 4) inner.spread = arc.spread;  // swept hulls
    // The inner model in a box about the start (a cage's lower bounds): a frame covers
    // everything from a box just inside it to one just outside it.
    if (random() % 2) inner.window = random_box(scene, builder, random);
    problem = check_arc(scene, builder, arc, outer, inner, points, random, tally);
  }
  return problem;
}

bool inside_eroded(const Ring& t, const Rational& epsilon, const Point2& p) {
  // Every edge line of t at least epsilon away, on the inside: the epsilon-disc about p lies in t.
  for (int i = 0; i < 3; ++i) {
    const Point2& a = t[i];
    const Point2& b = t[(i + 1) % 3];
    const Rational cross =
        (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);  // |ab| * distance
    if (cross < 0) return false;
    const Rational length2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    if (cross * cross < epsilon * epsilon * length2) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("an eroded triangle lies in the erosion, also when epsilon exceeds its inradius",
          "[model][erosion]") {
  std::mt19937_64 random(20261216);
  long inside = 0, empty = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Random triangles, many of them thin (one side squeezed by up to 1/1000).
    Ring t;
    const Rational squeeze(1, std::uniform_int_distribution<int>(1, 1000)(random));
    for (int i = 0; i < 3; ++i)
      t.push_back(Point2{unit_random(random), squeeze * unit_random(random)});
    if (geom::orientation(t[0], t[1], t[2]) == 0) continue;
    t = geom::oriented(t, true);
    // Its inradius: twice the area over the perimeter, bounded from both sides.
    const Rational twice_area = geom::twice_signed_area(t);
    Rational perimeter_up = 0, perimeter_down = 0;
    for (int i = 0; i < 3; ++i) {
      const Rational dx = t[(i + 1) % 3].x - t[i].x, dy = t[(i + 1) % 3].y - t[i].y;
      perimeter_up += sqrt_upper(dx * dx + dy * dy);
      perimeter_down += sqrt_lower(dx * dx + dy * dy);
    }
    const Rational inradius_low = twice_area / perimeter_up,
                   inradius_high = twice_area / perimeter_down;
    // Epsilon from a thousandth of the inradius to a hundred times it.
    const double exponent = std::uniform_real_distribution<double>(-3, 2)(random);
    const Rational epsilon = inradius_low * Rational(std::pow(10.0, exponent));
    const std::optional<Ring> e = eroded_triangle(t, epsilon);
    INFO("trial " << trial << ", epsilon / inradius ~ " << to_double(epsilon / inradius_low));
    if (epsilon >= inradius_high) REQUIRE_FALSE(e.has_value());  // the erosion is empty
    if (epsilon <= inradius_low / 2) REQUIRE(e.has_value());     // and not needlessly empty
    if (!e) {
      ++empty;
      continue;
    }
    REQUIRE(e->size() == 3);
    for (const Point2& v : *e) REQUIRE(inside_eroded(t, epsilon, v));  // hence the whole hull
    // And random points of it (the corners could be right while the ring is the wrong set).
    for (int s = 0; s < 20; ++s) {
      const Rational u = (unit_random(random) + 1) / 2, w = (unit_random(random) + 1) / 2;
      if (u + w > 1) continue;
      const Point2& a = (*e)[0];
      const Point2& b = (*e)[1];
      const Point2& c = (*e)[2];
      const Point2 p{a.x + u * (b.x - a.x) + w * (c.x - a.x),
                     a.y + u * (b.y - a.y) + w * (c.y - a.y)};
      REQUIRE(inside_eroded(t, epsilon, p));
      ++inside;
    }
  }
  CHECK(inside > 1000);
  CHECK(empty > 100);
}

TEST_CASE("the models contain and lie in F(theta) on the thin-obstacle scenes of issue 18",
          "[model]") {
  std::mt19937_64 random(18);
  Tally tally;
  for (const char* name : {"regression/keyhole-plate.yaml", "regression/peg-in-square-hole.yaml",
                           "regression/peg-in-square-hole-decidable.yaml"}) {
    INFO(name);
    CHECK(check_scene(cagecheck::test::data_scene(name), random, 6, 120, tally).empty());
  }
  CHECK(tally.outer_checked > 2000);
  CHECK(tally.inner_checked > 500);
}

TEST_CASE("the models contain and lie in F(theta) with a robot in the object's hole", "[model]") {
  // The outer model adds the plate around the hole for these robots (slice/hole_ring.hpp).
  std::mt19937_64 random(38);
  Tally tally;
  for (const char* name :
       {"examples/annulus-robot-in-hole.yaml", "examples/hexagonal-ring-robot-in-hole.yaml",
        "regression/holed-seed77-787467-robot-in-hole.yaml"}) {
    INFO(name);
    CHECK(check_scene(cagecheck::test::data_scene(name), random, 8, 120, tally).empty());
  }
  CHECK(tally.outer_checked > 2000);
  CHECK(tally.inner_checked > 500);
}

TEST_CASE("the models contain and lie in F(theta) on glyphs with convex holes", "[model][holes]") {
  // Their robot shapes are the filled outline less the holes (slice/holed_body.hpp): the glyphs'
  // inner and outer polygons, an 8 (two holes, two filled pieces) and a B (two holes, three).
  std::mt19937_64 random(39);
  Tally tally;
  for (const char* name :
       {"benchmark/glyphs/eight-5-robots.yaml", "benchmark/glyphs/B-3-robots.yaml"}) {
    INFO(name);
    const CurvedScene curved = load_curved_scene_file(cagecheck::test::data_path(name));
    const auto flat = std::get<FlattenedScene>(flatten(curved, default_flatten_tolerance(curved)));
    for (const Scene* scene : {&flat.inner, &flat.outer}) {
      REQUIRE(holed_body(geom::body_frame(scene->object, scene->reference)).has_value());
      CHECK(check_scene(*scene, random, 3, 100, tally).empty());
    }
  }
  CHECK(tally.outer_checked > 2000);
  CHECK(tally.inner_checked > 500);
}

TEST_CASE("properties: the models contain and lie in F(theta)", "[property][model]") {
  property("outer slices contain F(theta), inner slices lie in it, on every family", 12, [] {
    const Scene scene = *cagecheck::testing::generated_scenes();
    std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
    Tally tally;
    const std::string problem = check_scene(scene, random, 3, 60, tally);
    if (!problem.empty()) RC_FAIL(problem);
    RC_ASSERT(tally.outer_checked > 0);
  });
  property("outer slices contain F(theta), inner slices lie in it, on thin obstacles", 12, [] {
    const Scene scene = generate_scene("thin", 18, *rc::gen::inRange<std::uint64_t>(0, 1000000));
    std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
    Tally tally;
    const std::string problem = check_scene(scene, random, 3, 60, tally);
    if (!problem.empty()) RC_FAIL(problem);
    RC_ASSERT(tally.outer_checked > 0);
  });
}
