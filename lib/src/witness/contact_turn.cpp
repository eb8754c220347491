#include "witness/contact_turn.hpp"

#include "geometry/certified_box.hpp"
#include "geometry/convex_overlap.hpp"
#include "geometry/double_interval.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

namespace cagecheck::detail {
namespace {

// A polynomial of degree at most 4 in v in [0, 1] (u = U v), coefficients of v^0 .. v^4, in
// exact rationals or in intervals of doubles that hold them (DoubleInterval).
template <class T>
using Poly = std::array<T, 5>;

template <class T>
Poly<T> operator+(const Poly<T>& a, const Poly<T>& b) {
  Poly<T> c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] + b[i];
  return c;
}
template <class T>
Poly<T> operator-(const Poly<T>& a, const Poly<T>& b) {
  Poly<T> c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] - b[i];
  return c;
}
// The factor converts to T (gmpxx's expression templates would not deduce it).
template <class T>
Poly<T> scaled(const Poly<T>& a, const std::type_identity_t<T>& k) {
  Poly<T> c;
  for (int i = 0; i < 5; ++i) c[i] = a[i] * k;
  return c;
}
// Products stay within degree 4 here (quadratics times quadratics).
template <class T>
Poly<T> operator*(const Poly<T>& a, const Poly<T>& b) {
  Poly<T> c;
  for (int i = 0; i < 5; ++i) c[i] = T(0);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; i + j < 5; ++j) c[i + j] += a[i] * b[j];
  }
  return c;
}
template <class T>
Poly<T> constant(const T& c) {
  Poly<T> p;
  for (int i = 0; i < 5; ++i) p[i] = T(0);
  p[0] = c;
  return p;
}

constexpr int kChoose[5][5] = {
    {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

// p >= 0 on [0, 1] when its Bernstein coefficients of degree 4 are all >= 0:
// b_k = sum_{j <= k} C(k, j) / C(4, j) a_j.
bool nonnegative(const Poly<Rational>& p) {
  for (int k = 0; k < 5; ++k) {
    Rational b = 0;
    for (int j = 0; j <= k; ++j) {
      Rational weight(kChoose[k][j], kChoose[4][j]);
      weight.canonicalize();  // 2/4, 3/6: GMP's arithmetic is defined on canonical operands only
      b += p[j] * weight;
    }
    if (b < 0) return false;
  }
  return true;
}

// The same test on enclosures of the coefficients: true or false when the exact test would
// certainly answer so (every Bernstein coefficient's enclosure >= 0, or one's < 0), empty when
// an enclosure straddles 0 and only the exact test can tell. The coefficients times 12, whose
// weights 12 C(k, j) / C(4, j) are integers (exact doubles): the signs are the same.
std::optional<bool> nonnegative(const Poly<DoubleInterval>& p) {
  bool certain = true;
  for (int k = 0; k < 5; ++k) {
    DoubleInterval b(0);
    for (int j = 0; j <= k; ++j) b += p[j] * DoubleInterval(12.0 * kChoose[k][j] / kChoose[4][j]);
    if (b.certainly_negative()) return false;
    if (!b.certainly_nonnegative()) certain = false;
  }
  if (certain) return true;
  return std::nullopt;
}

// The turn's polynomials in one number type: u = U v, W = 1 + u^2, and the centre turned back
// by t, times W: Q = (1 - u^2) c + 2 u (c.y, -c.x). The conditions below are those of
// turn_keeps_clear, each in either type.
template <class T>
struct TurnPolys {
  Poly<T> u, W, Qx, Qy;
  T cx, cy, c2, r2;

  TurnPolys(const T& U, const T& centre_x, const T& centre_y, const T& radius)
      : cx(centre_x),
        cy(centre_y),
        c2(centre_x * centre_x + centre_y * centre_y),
        r2(radius * radius) {
    u = constant(T(0));
    u[1] = U;
    const Poly<T> u2 = u * u;
    W = constant(T(1)) + u2;
    const Poly<T> one_minus = constant(T(1)) - u2;
    Qx = scaled(one_minus, cx) + scaled(u, T(2) * cy);
    Qy = scaled(one_minus, cy) - scaled(u, T(2) * cx);
  }

  // |q - a|^2 >= r^2, times W: (|c|^2 + |a|^2 - r^2) W - 2 a . Q >= 0 (|q| = |c|).
  Poly<T> vertex(const T& ax, const T& ay) const {
    return scaled(W, c2 + ax * ax + ay * ay - r2) - scaled(Qx, T(2) * ax) - scaled(Qy, T(2) * ay);
  }
  // Outside the edge's open rectangle: its projection never inside (0, L^2) ("before",
  // "after"), or its distance to the edge's line never below the radius ("off the line").
  std::array<Poly<T>, 3> edge(const T& ax, const T& ay, const T& bx, const T& by) const {
    const T dx = bx - ax, dy = by - ay;
    const T L2 = dx * dx + dy * dy;
    const Poly<T> Rx = Qx - scaled(W, ax);
    const Poly<T> Ry = Qy - scaled(W, ay);
    const Poly<T> S = scaled(Rx, dx) + scaled(Ry, dy);  // W times the projection
    const Poly<T> H = scaled(Ry, dx) - scaled(Rx, dy);  // W times the cross product
    return {scaled(S, T(-1)), S - scaled(W, L2), H * H - scaled(W * W, r2 * L2)};
  }
};

// Whether the exact test passes, asked of the enclosures first.
// (`filtered` false: the rationals alone, for the tests that check the enclosures change no
// answer.)
class Conditions {
 public:
  Conditions(const Rational& U, const Point2& centre, const Rational& radius, bool filtered)
      : exact_(U, centre.x, centre.y, radius),
        enclosed_(DoubleInterval::of(U), DoubleInterval::of(centre.x), DoubleInterval::of(centre.y),
                  DoubleInterval::of(radius)),
        filtered_(filtered) {}

  bool vertex_clear(const Point2& a) const {
    if (filtered_) {
      if (const auto quick =
              nonnegative(enclosed_.vertex(DoubleInterval::of(a.x), DoubleInterval::of(a.y))))
        return *quick;
    }
    return nonnegative(exact_.vertex(a.x, a.y));
  }
  // One of the edge's three conditions holds.
  bool edge_clear(const Point2& a, const Point2& b) const {
    std::array<bool, 3> doubtful{true, true, true};
    if (filtered_) {
      const auto quick = enclosed_.edge(DoubleInterval::of(a.x), DoubleInterval::of(a.y),
                                        DoubleInterval::of(b.x), DoubleInterval::of(b.y));
      bool any_doubtful = false;
      for (int i = 0; i < 3; ++i) {
        const std::optional<bool> holds = nonnegative(quick[i]);
        if (holds && *holds) return true;
        doubtful[i] = !holds;
        any_doubtful = any_doubtful || doubtful[i];
      }
      if (!any_doubtful) return false;
    }
    const auto exact = exact_.edge(a.x, a.y, b.x, b.y);
    for (int i = 0; i < 3; ++i) {
      if (doubtful[i] && nonnegative(exact[i])) return true;
    }
    return false;
  }

 private:
  TurnPolys<Rational> exact_;
  TurnPolys<DoubleInterval> enclosed_;
  bool filtered_;
};

}  // namespace

bool turn_keeps_clear(const std::vector<Ring>& body, const Point2& centre, const Rational& radius,
                      const ExactRotation& turn, bool filtered) {
  // |phi| < pi/2, so that u = tan(t/2) runs monotonically from 0 to U = sin / (1 + cos).
  if (turn.cos <= 0) return false;
  const Rational U = turn.sin / (1 + turn.cos);
  const Conditions conditions(U, centre, radius, filtered);
  const Rational c2 = centre.x * centre.x + centre.y * centre.y;
  const Rational r2 = radius * radius;
  // The centre turned back by any t between 0 and phi lies within the chord to its end,
  // |c| 2 sin(|phi|/2) = sqrt(2 |c|^2 (1 - cos phi)), of where it starts (the chord grows with
  // |t| up to a half turn). A triangle whose certified box lies farther than the radius plus that
  // from the centre's is clear all along the turn, by the triangle inequality: its exact
  // conditions are skipped (docs/theory.md, "The witness validator"). The cull never decides
  // "not clear".
  const double chord = std::sqrt(upper(2 * c2 * (1 - turn.cos))) * (1 + 1e-12) + 1e-300;
  const double reach = upper(radius) + chord;
  const CertifiedBox centre_box = box_of(centre, centre);
  for (const Ring& t : body) {
    if (filtered && apart(box_of(t), centre_box, reach)) continue;
    // At the start (v = 0, q = c) the centre is clear of the triangle; with every edge kept at
    // distance >= radius > 0 after that, it cannot enter the triangle without crossing one.
    if (squared_distance_to_triangle(centre, t) < r2) return false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Point2& a = t[i];
      const Point2& b = t[(i + 1) % t.size()];
      if (!conditions.vertex_clear(a) || !conditions.vertex_clear(b)) return false;
      if (!conditions.edge_clear(a, b)) return false;
    }
  }
  return true;
}

}  // namespace cagecheck::detail
