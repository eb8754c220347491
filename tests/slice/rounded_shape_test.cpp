// Robot shapes placed with rounded vertices (lib/src/rounded_shape.*, issue 7): each vertex lands
// within the margin of its exact place, shapes whose features could touch when moved that far
// are refused, and the slices built with them are still an outer superset and an inner subset of
// the exact ones (the radius moves by the margin in the safe direction).
#include "slice/rounded_shape.hpp"
#include "slice/slice_builder.hpp"

#include <cagecheck/io/scene_file.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

KPoint pt(long x, long y, long den = 1) {
  return KPoint(FT(x) / FT(den), FT(y) / FT(den));
}

// The star of the paper's figures with one robot far from it (one C-obstacle, no overlaps).
const char* kStarScene = R"(object:
  vertices: [[0.995, 0.1], [0.503, 0.362], [0.411, 0.912], [-0.062, 0.617], [-0.584, 0.812],
             [-0.565, 0.255], [-0.995, -0.1], [-0.503, -0.362], [-0.411, -0.912], [0.062, -0.617],
             [0.584, -0.812], [0.565, -0.255]]
robots:
  - {center: [3.1, 0.7], radius: 0.6}
)";

std::vector<BoundarySegment> square(long x0, long y0, long x1, long y1, long den) {
  std::vector<BoundarySegment> out;
  append_piece_boundary(
      ConvexPiece{pt(x0, y0, den), pt(x1, y0, den), pt(x1, y1, den), pt(x0, y1, den)}, out);
  return out;
}

}  // namespace

TEST_CASE("rounded placements stay within the margin of the exact ones", "[rounded]") {
  const Scene scene = parse_scene(kStarScene, "star");
  const SliceBuilder builder(scene);
  const SliceModel exact_model{DiscBound::Inscribed, Rational(1, 20), 16, {}, false};
  const ExactRotation rotation = rotation_near(0.7, 0.01);
  const double margin = to_double(builder.rounding_margin(scene.robots.front()));
  REQUIRE(margin > 0);
  // The same shape at theta = 0 about the origin, placed by RoundedShape and compared vertex by
  // vertex with the exact rotation and translation (exactly: squared distance <= margin^2 / 2).
  const Robot& robot = scene.robots.front();
  const Scene at_origin = [&] {
    Scene s = scene;
    s.robots.front().center = Point2{0, 0};
    return s;
  }();
  const std::vector<BoundarySegment> unplaced =
      SliceBuilder(at_origin).segments(identity_rotation(), exact_model);
  const RoundedShape shape(unplaced, margin);
  REQUIRE(shape.movable());
  const auto placed = shape.placed(rotation, robot.center);
  REQUIRE(placed);
  REQUIRE(placed->size() == unplaced.size());
  const FT c = to_ft(rotation.cos), s = to_ft(rotation.sin);
  const KVector t = to_kernel(robot.center) - CGAL::ORIGIN;
  auto exact_place = [&](const KPoint& p) {
    return KPoint(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + t;
  };
  const FT bound = FT(margin) * FT(margin) / 2;
  for (std::size_t i = 0; i < unplaced.size(); ++i) {
    CHECK(CGAL::squared_distance((*placed)[i].source, exact_place(unplaced[i].source)) <= bound);
    CHECK(CGAL::squared_distance((*placed)[i].target, exact_place(unplaced[i].target)) <= bound);
    CHECK((*placed)[i].left == unplaced[i].left);
    CHECK((*placed)[i].right == unplaced[i].right);
  }
  // Shared vertices stay shared: the placed boundary is still closed, so its arrangement's
  // labels are consistent (the constructor throws otherwise) and it covers one region.
  const CoverArrangement arrangement(*placed);
  CHECK_FALSE(arrangement.component_at(to_kernel(robot.center)));
  CHECK(arrangement.component_at(pt(100, 100)));
}

TEST_CASE("rounded outer slices lose, rounded inner slices gain, never the other way",
          "[rounded]") {
  const Scene scene = parse_scene(kStarScene, "star");
  const SliceBuilder builder(scene);
  const ExactRotation rotation = rotation_near(2.3, 0.01);
  for (const DiscBound disc : {DiscBound::Inscribed, DiscBound::Circumscribed}) {
    const SliceModel exact_model{disc, Rational(1, 30), 16, {}, false};
    SliceModel rounded_model = exact_model;
    rounded_model.rounded_robots = true;
    const std::vector<BoundarySegment> exact = builder.segments(rotation, exact_model);
    const CoverArrangement rounded(builder.segments(rotation, rounded_model));
    // Every vertex of the exact C-obstacle lies on its boundary (free: touching is allowed). The
    // rounded outer C-obstacle is shrunk, so the vertex stays free; the rounded inner one is
    // grown, so the vertex is covered. A margin applied the wrong way round fails both.
    for (const BoundarySegment& seg : exact) {
      const bool free = rounded.component_at(seg.source).has_value();
      CHECK(free == (disc == DiscBound::Inscribed));
    }
  }
}

TEST_CASE("shapes whose features could meet when moved are refused", "[rounded]") {
  const double margin = std::ldexp(1.0, -36);
  // Two unit squares 2^-40 apart: closer than four margins.
  std::vector<BoundarySegment> close = square(0, 0, 1, 1, 1);
  const long far_den = 1L << 40;
  for (const BoundarySegment& s : square(far_den + 1, 0, 2 * far_den, far_den, far_den))
    close.push_back(s);
  const RoundedShape refused(close, margin);
  CHECK_FALSE(refused.movable());
  CHECK_FALSE(refused.placed(rotation_near(0.5, 0.01), Point2{0, 0}));
  // A gap of 1/1024 is ample.
  std::vector<BoundarySegment> apart = square(0, 0, 1024, 1024, 1024);
  for (const BoundarySegment& s : square(1025, 0, 2048, 1024, 1024)) apart.push_back(s);
  const RoundedShape accepted(apart, margin);
  CHECK(accepted.movable());
  CHECK(accepted.placed(rotation_near(0.5, 0.01), Point2{Rational(1, 3), Rational(-2, 7)}));
  // A spike narrower than the margins: its tip is near the opposite edge.
  std::vector<BoundarySegment> spike;
  append_piece_boundary(ConvexPiece{pt(0, 0), pt(1, 0), pt(0, 1, far_den)}, spike);
  CHECK_FALSE(RoundedShape(spike, margin).movable());
}

TEST_CASE("a margin below the placement's rounding error is refused", "[rounded]") {
  const RoundedShape shape(square(0, 0, 1, 1, 3), 1e-30);
  REQUIRE(shape.movable());
  CHECK_FALSE(shape.placed(rotation_near(0.5, 0.01), Point2{Rational(1, 3), 0}));
}
