// Exact rings written as integer points, for hand-made polygons in the geometry tests.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <initializer_list>
#include <utility>

namespace cagecheck::test {

/// The ring with these integer corners, in the order given.
inline Ring ring(std::initializer_list<std::pair<int, int>> points) {
  Ring out;
  for (const auto& [x, y] : points) out.push_back(Point2{Rational(x), Rational(y)});
  return out;
}

}  // namespace cagecheck::test
