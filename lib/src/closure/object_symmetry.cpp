#include "closure/object_symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cagecheck::detail {
namespace {

// v turned about c by a quarter turn counter-clockwise (exact).
Point2 quarter_turn(const Point2& v, const Point2& c) {
  return Point2{c.x - (v.y - c.y), c.y + (v.x - c.x)};
}

Point2 half_turn(const Point2& v, const Point2& c) {
  return Point2{c.x + c.x - v.x, c.y + c.y - v.y};
}

// Whether `turned` is `ring` with its vertices shifted cyclically (a rotation keeps the order's
// orientation, so no reversal is needed).
bool same_ring(const Ring& turned, const Ring& ring) {
  if (turned.size() != ring.size() || ring.empty()) return false;
  const auto first = std::find(ring.begin(), ring.end(), turned.front());
  if (first == ring.end()) return false;
  const std::size_t shift = static_cast<std::size_t>(first - ring.begin());
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!(turned[i] == ring[(i + shift) % ring.size()])) return false;
  }
  return true;
}

template <class Turn>
bool invariant(const PolygonWithHoles& object, const Point2& centre, Turn turn) {
  const auto turned = [&](const Ring& r) {
    Ring out;
    out.reserve(r.size());
    for (const Point2& v : r) out.push_back(turn(v, centre));
    return out;
  };
  if (!same_ring(turned(object.outer), object.outer)) return false;
  // Each hole turned must be a hole: the turn is one-to-one and the holes are distinct, so the
  // holes are then mapped onto themselves.
  for (const Ring& hole : object.holes) {
    const Ring t = turned(hole);
    if (std::none_of(object.holes.begin(), object.holes.end(),
                     [&](const Ring& h) { return same_ring(t, h); }))
      return false;
  }
  return true;
}

}  // namespace

int symmetry_order(const PolygonWithHoles& object, const Point2& centre) {
  if (object.outer.size() < 3) return 1;
  if (invariant(object, centre, quarter_turn)) return 4;
  if (invariant(object, centre, half_turn)) return 2;
  return 1;
}

ExactRotation turned_by_symmetry(const ExactRotation& r, int k, long turns) {
  if (k != 1 && k != 2 && k != 4) throw std::invalid_argument("turned_by_symmetry: k is 1, 2 or 4");
  if (k == 1 || turns == 0) return r;
  // The matrix: a half turn negates, a quarter turn maps (c, s) to (-s, c).
  const long quarters = (4 / k) * turns;
  ExactRotation out = r;
  for (long q = ((quarters % 4) + 4) % 4; q > 0; --q) out = ExactRotation{-out.sin, out.cos, 0, 0};
  // The angle: shifted by turns * 2 pi / k, with pi bounded by its two neighbouring doubles and
  // a margin far above the rounding of the sums (the bounds are for labels and reports; the
  // witness validator recomputes every angle from the exact cos and sin).
  const double shift = static_cast<double>(turns) * 2 * M_PI / k;
  const double slack =
      1e-15 * (1 + std::abs(shift) + std::abs(r.angle_lower) + std::abs(r.angle_upper));
  out.angle_lower =
      std::nextafter(r.angle_lower + shift - slack, -std::numeric_limits<double>::infinity());
  out.angle_upper =
      std::nextafter(r.angle_upper + shift + slack, std::numeric_limits<double>::infinity());
  return out;
}

}  // namespace cagecheck::detail
