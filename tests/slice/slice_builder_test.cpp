// How tight an arc's models are where the object's sides face a robot (docs/theory.md, "Rotation
// cores"): with a spread, the outer model holds the robot at full radius against the rotation
// core, whose side stays at h cos(alpha), and the inner one against the swept hull, which sticks
// out as far as the object itself does at the arc's ends. The disc polygons reach the circle in
// those sides' normal directions, so the C-obstacle's edge there is the side moved by the radius
// itself. Soundness of both models is model_containment_test.cpp's; this checks that nothing is
// given away beyond it.
#include "slice/slice_builder.hpp"
#include "geometry/rotation_core.hpp"
#include "slice/cover_arrangement.hpp"

#include <catch2/catch.hpp>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

// A square of half-width 1 turned by about 0.3 rad (its sides' normals far from every corner of
// a spread disc polygon), one robot of radius 1/2 at distance 3 along the normal u of one side.
struct FacingScene {
  ExactRotation turn = rotation_near(0.3, 1e-9);
  Point2 u{turn.cos, turn.sin};
  Rational radius{1, 2};
  Scene scene;
  FacingScene() {
    for (const Point2& v : {Point2{1, -1}, Point2{1, 1}, Point2{-1, 1}, Point2{-1, -1}})
      scene.object.outer.push_back(turn.apply(v));
    scene.reference = Point2{0, 0};
    scene.reference_given = true;
    scene.robots.push_back(Robot{Point2{3 * u.x, 3 * u.y}, radius});
  }
  // The reference point at distance t from the robot's centre, towards the object.
  Point2 at(const Rational& t) const { return Point2{(3 - t) * u.x, (3 - t) * u.y}; }
};

bool free_in(const SliceBuilder& builder, const SliceModel& model, const Point2& p) {
  const CoverArrangement slice(builder.segments(identity_rotation(), model));
  return slice.component_at(to_kernel(p)).has_value();
}

}  // namespace

TEST_CASE("along a rotation core's side the outer model keeps the robot's full radius",
          "[slice][core]") {
  const FacingScene f;
  const SliceBuilder builder(f.scene);
  const ExactRotation spread = rotation_near(0.01, 1e-9);
  // Epsilon of the arc: the eroded part reaches only r - epsilon + 1 along u.
  const SliceModel outer{
      DiscBound::Inscribed, builder.rho() * Rational(1, 100), 32, {}, false, spread};
  // Covered up to r + cos(alpha) (the core's side at h cos alpha, h = 1), to within the
  // polygon's cos(1e-8); a 32-gon between its corners would fall short by r (1 - cos 0.1).
  const Rational reach = f.radius + spread.cos;
  CHECK_FALSE(free_in(builder, outer, f.at(reach * Rational(999999, 1000000))));
  CHECK(free_in(builder, outer, f.at(reach * Rational(1000001, 1000000))));
}

TEST_CASE("along a swept hull's side the inner model grows the robot by nothing", "[slice][core]") {
  const FacingScene f;
  const SliceBuilder builder(f.scene);
  const ExactRotation spread = rotation_near(0.01, 1e-9);
  const SliceModel inner{
      DiscBound::Circumscribed, builder.rho() * Rational(1, 100), 32, {}, false, spread};
  // Free beyond r + cos(alpha) + sin(alpha): the square's corners (1, 1) and (1, -1) turned by
  // -alpha and alpha reach that far along the side's normal, and span a side of the hull with
  // that normal. A circumscribed 32-gon between its tangent points would stand out by about
  // r (1 / cos 0.1 - 1).
  const Rational reach = f.radius + spread.cos + spread.sin;
  CHECK(free_in(builder, inner, f.at(reach * Rational(1000001, 1000000))));
  CHECK_FALSE(free_in(builder, inner, f.at(reach * Rational(999999, 1000000))));
}
