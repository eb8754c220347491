#include "geometry/eroded_triangle.hpp"

#include "geometry/exact_bounds.hpp"

#include <array>

namespace cagecheck::detail {

// Triangle t (counter-clockwise) with each edge line moved inward by at least `epsilon`: a
// subset of t eroded by the epsilon-disc, or nothing. The erosion of a convex set is the
// intersection of its edge half-planes moved inward (a disc about x lies in every half-plane iff
// it lies in their intersection), and each edge normal's length is bounded above by a rational,
// so each moved half-plane lies inside its exact erosion. The three moved lines always meet in a
// triangle, but once epsilon reaches the inradius it is t reflected through its incentre and
// enlarged, outside t: that triangle once blocked real free space and made `caged` wrong
// (docs/theory.md, "Eroded obstacles"). So the result is kept only when each of its corners lies
// strictly inside the third moved half-plane: then every corner satisfies all three
// constraints, and so does their convex hull, which is therefore inside the erosion.
std::optional<Ring> eroded_triangle(const Ring& t, const Rational& epsilon) {
  if (epsilon == 0) return t;
  // Line i through t[i], t[i+1]: a_i x + b_i y <= c_i describes the interior side.
  struct Line {
    Rational a, b, c;
  };
  std::array<Line, 3> lines;
  for (int i = 0; i < 3; ++i) {
    const Point2& p = t[i];
    const Point2& q = t[(i + 1) % 3];
    // Interior on the left of p -> q: outward normal (dy, -dx).
    const Rational a = q.y - p.y;
    const Rational b = p.x - q.x;
    const Rational c = a * p.x + b * p.y;
    lines[i] = Line{a, b, c - epsilon * sqrt_upper(a * a + b * b)};
  }
  Ring out;
  for (int i = 0; i < 3; ++i) {
    // Vertex i of the result: lines i-1 and i; it must lie strictly inside line i+1.
    const Line& l1 = lines[(i + 2) % 3];
    const Line& l2 = lines[i];
    const Line& opposite = lines[(i + 1) % 3];
    const Rational det = l1.a * l2.b - l1.b * l2.a;
    if (det == 0) return std::nullopt;
    const Point2 v{(l1.c * l2.b - l1.b * l2.c) / det, (l1.a * l2.c - l1.c * l2.a) / det};
    if (!(opposite.a * v.x + opposite.b * v.y < opposite.c)) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

}  // namespace cagecheck::detail
