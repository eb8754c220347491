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

/// Whether the two rings are the same cyclic sequence of exact points (any first corner).
inline bool same_cyclic_ring(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t shift = 0; shift < b.size(); ++shift) {
    bool all = true;
    for (std::size_t k = 0; k < a.size() && all; ++k) all = a[k] == b[(k + shift) % b.size()];
    if (all) return true;
  }
  return a.empty();
}

}  // namespace cagecheck::test
