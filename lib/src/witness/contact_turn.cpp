#include "witness/contact_turn.hpp"

#include "geometry/convex_overlap.hpp"

#include <array>

namespace cagecheck::detail {
namespace {

// A polynomial of degree at most 4 in v in [0, 1] (u = U v), coefficients of v^0 .. v^4.
using Poly = std::array<Rational, 5>;

Poly operator+(const Poly& a, const Poly& b) {
  Poly c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] + b[i];
  return c;
}
Poly operator-(const Poly& a, const Poly& b) {
  Poly c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] - b[i];
  return c;
}
Poly scaled(const Poly& a, const Rational& k) {
  Poly c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] * k;
  return c;
}
// Products stay within degree 4 here (quadratics times quadratics).
Poly operator*(const Poly& a, const Poly& b) {
  Poly c;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; i + j < 5; ++j) c[i + j] += a[i] * b[j];
  }
  return c;
}

// p >= 0 on [0, 1] when its Bernstein coefficients of degree 4 are all >= 0:
// b_k = sum_{j <= k} C(k, j) / C(4, j) a_j.
bool nonnegative(const Poly& p) {
  static constexpr int kChoose[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  for (int k = 0; k < 5; ++k) {
    Rational b = 0;
    for (int j = 0; j <= k; ++j) b += p[j] * Rational(kChoose[k][j], kChoose[4][j]);
    if (b < 0) return false;
  }
  return true;
}

Poly constant(const Rational& c) {
  Poly p;
  p[0] = c;
  return p;
}

}  // namespace

bool turn_keeps_clear(const std::vector<Ring>& body, const Point2& centre, const Rational& radius,
                      const ExactRotation& turn) {
  // |phi| < pi/2, so that u = tan(t/2) runs monotonically from 0 to U = sin / (1 + cos).
  if (turn.cos <= 0) return false;
  const Rational U = turn.sin / (1 + turn.cos);
  // In v: u = U v, W = 1 + u^2, and the centre turned back by t, times W:
  // Q = (1 - u^2) c + 2 u (c.y, -c.x).
  Poly u;
  u[1] = U;
  const Poly u2 = u * u;
  const Poly W = constant(1) + u2;
  const Poly one_minus = constant(1) - u2;
  const Poly Qx = scaled(one_minus, centre.x) + scaled(u, 2 * centre.y);
  const Poly Qy = scaled(one_minus, centre.y) - scaled(u, 2 * centre.x);
  const Rational c2 = centre.x * centre.x + centre.y * centre.y;
  const Rational r2 = radius * radius;
  // |q - a|^2 >= r^2, times W: (|c|^2 + |a|^2 - r^2) W - 2 a . Q >= 0 (|q| = |c|).
  const auto vertex_clear = [&](const Point2& a) {
    const Poly g =
        scaled(W, c2 + a.x * a.x + a.y * a.y - r2) - scaled(Qx, 2 * a.x) - scaled(Qy, 2 * a.y);
    return nonnegative(g);
  };
  for (const Ring& t : body) {
    // At the start (v = 0, q = c) the centre is clear of the triangle; with every edge kept at
    // distance >= radius > 0 after that, it cannot enter the triangle without crossing one.
    if (squared_distance_to_triangle(centre, t) < r2) return false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Point2& a = t[i];
      const Point2& b = t[(i + 1) % t.size()];
      if (!vertex_clear(a) || !vertex_clear(b)) return false;
      // Outside the edge's open rectangle: its projection never inside (0, L^2), or its distance
      // to the edge's line never below the radius, over the whole turn.
      const Rational dx = b.x - a.x, dy = b.y - a.y;
      const Rational L2 = dx * dx + dy * dy;
      const Poly Rx = Qx - scaled(W, a.x);
      const Poly Ry = Qy - scaled(W, a.y);
      const Poly S = scaled(Rx, dx) + scaled(Ry, dy);  // W times the projection
      const Poly H = scaled(Ry, dx) - scaled(Rx, dy);  // W times the cross product
      const bool before = nonnegative(scaled(S, -1));
      const bool after = nonnegative(S - scaled(W, L2));
      const bool off_line = nonnegative(H * H - scaled(W * W, r2 * L2));
      if (!before && !after && !off_line) return false;
    }
  }
  return true;
}

}  // namespace cagecheck::detail
