// Links through hulls (lib/src/closure/hull_links.*, docs/theory.md "Links through hulls"): the
// components of two neighbouring arcs' outer slices that share a point of F(theta*), theta* the
// orientation the arcs share, must be joined, and every join must be one the overlay of both
// slices makes too (the hulls' free set lies in both slices'). theta* = 0 here, so that F(theta*)
// is decided exactly by the penetration test at the identity.
#include "support/property_support.hpp"

#include "closure/hull_links.hpp"
#include "geometry/rotation_core.hpp"
#include "scene/penetration.hpp"

#include <cagecheck/io/scene_file.hpp>

#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <set>
#include <sstream>

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::testing::property;

namespace {

// The outer model of the arc [lo, hi] (one end at 0): sample in the middle, epsilon from the
// largest angle to it, a rotation core when the spread allows one.
SliceModel outer_model(const SliceBuilder& builder, double lo, double hi, ExactRotation& sample,
                       bool rounded, const std::optional<Window>& window) {
  const double width = hi - lo;
  sample = rotation_near(lo + 0.5 * width, width / 64);
  double delta = std::max(hi - sample.angle_lower, sample.angle_upper - lo);
  delta = std::nextafter(delta + 1e-12, std::numeric_limits<double>::infinity());
  SliceModel m{DiscBound::Inscribed, builder.rho() * Rational(delta), 16, window, rounded};
  const ExactRotation spread = rotation_near(delta * (1 + 1e-6), delta * 1e-7);
  if (spread.angle_lower >= delta && spread.angle_upper <= kMaxCoreSpread) m.spread = spread;
  return m;
}

std::unique_ptr<ArcSlice> outer_slice(const SliceBuilder& builder, double lo, double hi,
                                      bool rounded, const std::optional<Window>& window) {
  ExactRotation sample;
  const SliceModel m = outer_model(builder, lo, hi, sample, rounded, window);
  std::vector<RobotFootprint> feet;
  auto s = std::make_unique<ArcSlice>(builder.segments(sample, m, {}, &feet), Deadline{});
  s->footprints = std::move(feet);
  s->window = window;
  s->boundary = s->arrangement.union_boundary();
  return s;
}

using Pairs = std::set<std::pair<std::size_t, std::size_t>>;

Pairs overlay_pairs(const ArcSlice& a, const ArcSlice& b) {
  Pairs out;
  const CoverArrangement both(a.boundary, b.boundary);
  for (const SharedPoint& sp : both.shared_points()) {
    const auto ca = a.arrangement.component_at(sp.point);
    const auto cb = b.arrangement.component_at(sp.point);
    if (ca && cb) out.insert({*ca, *cb});
  }
  return out;
}

Rational unit_random(std::mt19937_64& random) {
  constexpr long kDen = 1000003;
  return Rational(std::uniform_int_distribution<long>(-kDen, kDen)(random), kDen);
}

// Empty, or what went wrong.
std::string check_links(const Scene& scene, std::mt19937_64& random, int points) {
  const SliceBuilder builder(scene);
  if (!builder.robots_alone_convex()) return {};
  const int level = std::uniform_int_distribution<int>(3, 9)(random);
  const double width = 2 * M_PI / std::ldexp(1.0, level);
  const bool rounded = random() % 2;
  std::optional<Window> window;
  Rational reach = 2 * builder.rho();
  for (const Robot& r : scene.robots) {
    const Rational dx = r.center.x - scene.reference.x, dy = r.center.y - scene.reference.y;
    reach = std::max(reach, Rational(abs(dx) + r.radius + builder.rho()));
    reach = std::max(reach, Rational(abs(dy) + r.radius + builder.rho()));
  }
  if (random() % 2) {
    // A box about the start, half of its reach across: C-obstacles clipped, outside free.
    const KPoint p0 = to_kernel(scene.reference);
    const FT half = to_ft(reach / 2);
    window = Window{KPoint(p0.x() - half, p0.y() - half), KPoint(p0.x() + half, p0.y() + half)};
  }
  const auto a = outer_slice(builder, -width, 0, rounded, window);
  const auto b = outer_slice(builder, 0, width, rounded, window);
  const auto links = hull_links(*a, *b, Deadline{});
  if (!links) return "no links through hulls";
  Pairs joined;
  for (const ArcLink& l : *links) joined.insert({l.from_component, l.to_component});
  const Pairs overlay = overlay_pairs(*a, *b);
  for (const auto& p : joined) {
    if (!overlay.count(p)) return "a join the overlay does not make";
  }
  long checked = 0;
  for (int i = 0; i < points; ++i) {
    const Point2 p{scene.reference.x + reach * unit_random(random),
                   scene.reference.y + reach * unit_random(random)};
    if (!penetrations_at(scene, builder.body_triangles(), builder.obstacle_triangles(),
                         identity_rotation(), p)
             .empty())
      continue;
    const auto ca = a->arrangement.component_at(to_kernel(p));
    const auto cb = b->arrangement.component_at(to_kernel(p));
    if (!ca || !cb) return "a point free at theta = 0 is covered in an outer slice";
    ++checked;
    if (!joined.count({*ca, *cb})) {
      std::ostringstream out;
      out << "components " << *ca << " and " << *cb << " share the free point (" << to_string(p.x)
          << ", " << to_string(p.y) << ") at theta = 0 but are not joined; "
          << "arc width " << width << ", rounded " << rounded << ", window " << window.has_value()
          << "\n"
          << scene_to_yaml(scene);
      return out.str();
    }
  }
  if (checked == 0) return "no free point tried";
  return {};
}

}  // namespace

TEST_CASE("links through hulls join every pair of components that shares a free point", "[links]") {
  // A square held by four robots with room to move: inside, the start's component of each
  // slice; outside, the unbounded ones.
  const Scene scene = parse_scene(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [2.5, 0.1], radius: 0.7}
  - {center: [-0.1, 2.5], radius: 0.7}
  - {center: [-2.5, -0.1], radius: 0.7}
  - {center: [0.1, -2.5], radius: 0.7}
)",
                                  "square.yaml");
  std::mt19937_64 random(7);
  for (int round = 0; round < 6; ++round) CHECK(check_links(scene, random, 400).empty());
}

TEST_CASE("properties: links through hulls are sound and within the overlay's",
          "[property][links]") {
  property("ring scenes: every pair sharing a point of F(theta*) is joined", 16, [] {
    const char* family = *rc::gen::element("ring", "mixed");
    const Scene scene = generate_scene(family, 22, *rc::gen::inRange<std::uint64_t>(0, 1000000));
    RC_PRE(SliceBuilder(scene).robots_alone_convex());
    std::mt19937_64 random(*rc::gen::arbitrary<std::uint64_t>());
    const std::string problem = check_links(scene, random, 150);
    if (!problem.empty()) RC_FAIL(problem);
  });
}
