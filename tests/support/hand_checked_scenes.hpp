// Scenes whose slices are worked out by hand, shared by the tests that check them.
#pragma once

namespace cagecheck::test {

// Square of side 2 at the origin; robots of radius 1/2 at distance 2.2 on the axes. At theta = 0
// each robot blocks |x| or |y| beyond 2.2 - 1 - 0.5 = 0.7, and the corners of the rounded
// C-obstacles stay clear of the free square [-0.7, 0.7]^2: area 1.96 = 49/25, farthest point a
// corner at squared distance 2 * 0.49 = 49/50. The disc polygons have exact corners (or
// tangents) on the axes, so both bounds find the same exact numbers.
inline const char* kSquareInFour = R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [0, 2.2], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
  - {center: [0, -2.2], radius: 0.5}
)";

}  // namespace cagecheck::test
