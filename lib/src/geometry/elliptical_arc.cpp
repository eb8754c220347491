// Elliptical arcs cut into pieces with proven hulls (docs/theory.md, "Curved outlines", "Arcs").
// Doubles only propose where to cut; every property a hull relies on is decided in rational
// intervals that hold the true values.
#include "geometry/elliptical_arc.hpp"

#include "geometry/rational_interval.hpp"
#include "geometry/ring_geometry.hpp"

#include <cagecheck/geometry/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace cagecheck::detail {
namespace {

constexpr long kFirstBits = 128;
constexpr long kLastBits = 4096;

struct IPoint {
  RationalInterval x, y;
};

IPoint exact_point(const Point2& p) {
  return {RationalInterval::exactly(p.x), RationalInterval::exactly(p.y)};
}

RationalInterval cross(const IPoint& a, const IPoint& b) {
  return a.x * b.y - a.y * b.x;
}
RationalInterval dot(const IPoint& a, const IPoint& b) {
  return a.x * b.x + a.y * b.y;
}

// The arc's ellipse: x = centre + R(phi) (rx u.x, ry u.y) for u on the unit circle (SVG 1.1,
// F.6.5, in intervals), the unit vectors of its ends, and the way from one to the other.
struct ArcFrame {
  IPoint centre;
  RationalInterval cos, sin, rx, ry;
  IPoint u_from, u_to;
  int direction = 1;       // +1: the angle of u grows from u_from to u_to
  double start_angle = 0;  // of u_from, radians (doubles: to propose cuts only)
  double sweep_angle = 0;  // radians, in (0, 2 pi)
  long bits = kFirstBits;
};

RationalInterval rounded(const RationalInterval& v, long bits) {
  return rounded_out(v, bits);
}

// The sweep from the flags, which SVG's choice of centre makes exact: below a half turn without
// the large-arc flag, above it with, a half turn where the centre is the chord's midpoint.
double sweep_of(const ArcFrame& f, bool large_arc, bool half_turn) {
  if (half_turn) return M_PI;
  const double c = f.direction * cross(f.u_from, f.u_to).midpoint().get_d();
  const double d = dot(f.u_from, f.u_to).midpoint().get_d();
  const double a = std::atan2(c, d);
  if (large_arc) return a < 0 ? a + 2 * M_PI : M_PI;
  return std::clamp(a, 1e-12, M_PI);
}

// The frame at `bits` bits, or nothing where that precision cannot tell the shape.
std::optional<ArcFrame> frame_of(const Point2& from, const Point2& to, const EllipticalArc& arc,
                                 long bits) {
  ArcFrame f;
  f.bits = bits;
  if (arc.rx == arc.ry) {  // a circle: its rotation changes nothing
    f.cos = RationalInterval::exactly(1);
    f.sin = RationalInterval::exactly(0);
  } else {
    auto c = cos_degrees(arc.rotation_degrees, bits), s = sin_degrees(arc.rotation_degrees, bits);
    if (!c || !s) return std::nullopt;
    f.cos = *c;
    f.sin = *s;
  }
  const auto dx = RationalInterval::exactly((from.x - to.x) / 2);
  const auto dy = RationalInterval::exactly((from.y - to.y) / 2);
  const RationalInterval x1 = rounded(f.cos * dx + f.sin * dy, bits);  // x1' of F.6.5.1
  const RationalInterval y1 = rounded(f.cos * dy - f.sin * dx, bits);  // y1'
  f.rx = RationalInterval::exactly(arc.rx);
  f.ry = RationalInterval::exactly(arc.ry);
  const RationalInterval rx2 = square(f.rx), ry2 = square(f.ry);
  const RationalInterval reach = rounded(square(x1) / rx2 + square(y1) / ry2, bits);  // F.6.6.2
  IPoint centre_prime{RationalInterval::exactly(0), RationalInterval::exactly(0)};
  bool half_turn = true;
  if (reach.lo > 1) {  // radii too short: scaled up until they just reach, centre at the midpoint
    const RationalInterval scale = sqrt_of(reach, bits);
    f.rx = rounded(f.rx * scale, bits);
    f.ry = rounded(f.ry * scale, bits);
  } else if (reach.hi < 1) {
    const RationalInterval den = rx2 * square(y1) + ry2 * square(x1);
    if (!den.certainly_positive()) return std::nullopt;
    RationalInterval coef = sqrt_of(rounded((rx2 * ry2 - den) / den, bits), bits);  // F.6.5.2
    if (arc.large_arc == arc.sweep) coef = -coef;
    centre_prime = {rounded(coef * f.rx * y1 / f.ry, bits),
                    rounded(-(coef * f.ry * x1 / f.rx), bits)};
    half_turn = false;
  } else if (!(reach.is_exact() && reach.lo == 1)) {
    return std::nullopt;
  }
  const auto mx = RationalInterval::exactly((from.x + to.x) / 2);
  const auto my = RationalInterval::exactly((from.y + to.y) / 2);
  f.centre = {rounded(f.cos * centre_prime.x - f.sin * centre_prime.y + mx, bits),
              rounded(f.sin * centre_prime.x + f.cos * centre_prime.y + my, bits)};
  f.u_from = {rounded((x1 - centre_prime.x) / f.rx, bits),
              rounded((y1 - centre_prime.y) / f.ry, bits)};
  f.u_to = {rounded((-x1 - centre_prime.x) / f.rx, bits),
            rounded((-y1 - centre_prime.y) / f.ry, bits)};
  f.direction = arc.sweep ? 1 : -1;
  f.start_angle = std::atan2(f.u_from.y.midpoint().get_d(), f.u_from.x.midpoint().get_d());
  f.sweep_angle = sweep_of(f, arc.large_arc, half_turn);
  return f;
}

// The point of the ellipse at unit vector u.
IPoint image(const ArcFrame& f, const IPoint& u) {
  const RationalInterval ax = f.rx * u.x, ay = f.ry * u.y;
  return {rounded(f.centre.x + f.cos * ax - f.sin * ay, f.bits),
          rounded(f.centre.y + f.sin * ax + f.cos * ay, f.bits)};
}

Rational floor_to(const Rational& v, const Rational& grid) {
  const Rational q = v / grid;
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return Rational(f) * grid;
}

Rational ceil_to(const Rational& v, const Rational& grid) {
  const Rational q = v / grid;
  mpz_class c;
  mpz_cdiv_q(c.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return Rational(c) * grid;
}

// The corners of the grid cells' box around p, and the grid point nearest its middle (inside).
struct SnappedPoint {
  std::vector<Point2> corners;
  Point2 vertex;
};

SnappedPoint snapped(const IPoint& p, const Rational& grid) {
  const Rational x0 = floor_to(p.x.lo, grid), x1 = ceil_to(p.x.hi, grid);
  const Rational y0 = floor_to(p.y.lo, grid), y1 = ceil_to(p.y.hi, grid);
  const Point2 vertex{floor_to(p.x.midpoint() + grid / 2, grid),
                      floor_to(p.y.midpoint() + grid / 2, grid)};
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, vertex};
}

enum class CutOutcome { done, too_coarse, uncertain };

// The unit vectors of the cuts: the ends' (in intervals) and exact rational ones between them.
std::vector<IPoint> cut_vectors(const ArcFrame& f, std::size_t n) {
  std::vector<IPoint> out{f.u_from};
  const double step = f.sweep_angle / static_cast<double>(n);
  const double aim = std::clamp(step / 64, 1e-15, 0.1);
  for (std::size_t k = 1; k < n; ++k) {
    const ExactRotation r =
        rotation_near(f.start_angle + f.direction * step * static_cast<double>(k), aim);
    out.push_back(exact_point(Point2{r.cos, r.sin}));
  }
  out.push_back(f.u_to);
  return out;
}

// Whether the piece from unit vector a to b is certainly less than a quarter turn in the arc's
// direction and certainly does not hold `start` (docs/theory.md, "Arcs": the pieces then
// make up the arc exactly).
bool piece_is_proper(const ArcFrame& f, const IPoint& a, const IPoint& b, const IPoint* start) {
  const RationalInterval turn = f.direction == 1 ? cross(a, b) : -cross(a, b);
  if (!turn.certainly_positive() || !dot(a, b).certainly_positive()) return false;
  if (!start) return true;
  const RationalInterval before = f.direction == 1 ? cross(a, *start) : -cross(a, *start);
  const RationalInterval after = f.direction == 1 ? cross(*start, b) : -cross(*start, b);
  return before.certainly_negative() || after.certainly_negative();
}

CutOutcome cut(const ArcFrame& f, const Point2& from, const Point2& to, std::size_t n,
               const Rational& limit, std::vector<FlatPiece>& out) {
  Rational grid(1);  // a power of two at most limit / 8
  while (grid > limit / 8) grid /= 2;
  while (2 * grid <= limit / 8) grid *= 2;
  const std::vector<IPoint> u = cut_vectors(f, n);
  std::vector<SnappedPoint> ends(n + 1);
  ends.front() = {{from}, from};
  ends.back() = {{to}, to};
  for (std::size_t k = 1; k < n; ++k) ends[k] = snapped(image(f, u[k]), grid);
  out.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (!piece_is_proper(f, u[k], u[k + 1], k == 0 ? nullptr : &u.front()))
      return CutOutcome::uncertain;
    // The tangents at the ends meet at (a + b) / (1 + a.b) on the unit circle's side.
    const IPoint apex_u{
        (u[k].x + u[k + 1].x) / (dot(u[k], u[k + 1]) + RationalInterval::exactly(1)),
        (u[k].y + u[k + 1].y) / (dot(u[k], u[k + 1]) + RationalInterval::exactly(1))};
    const SnappedPoint apex = snapped(image(f, apex_u), grid);
    FlatPiece piece{ends[k].vertex, ends[k].corners};
    piece.hull.insert(piece.hull.end(), ends[k + 1].corners.begin(), ends[k + 1].corners.end());
    piece.hull.insert(piece.hull.end(), apex.corners.begin(), apex.corners.end());
    const Rational squared = limit * limit;
    for (const Point2& p : piece.hull)
      if (geom::squared_distance_to_segment(p, ends[k].vertex, ends[k + 1].vertex) > squared)
        return CutOutcome::too_coarse;
    out.push_back(std::move(piece));
  }
  return CutOutcome::done;
}

// Pieces proposed from doubles: at most a sixth of a turn, and few enough that the apex lies
// about half the limit from the arc.
std::size_t proposed_pieces(const ArcFrame& f, const Rational& limit) {
  const double r = std::max(f.rx.hi.get_d(), f.ry.hi.get_d());
  const double ratio = 1.0 / (1.0 + limit.get_d() / (2 * r));
  const double angle = std::min(M_PI / 3, 2 * std::acos(std::clamp(ratio, -1.0, 1.0)));
  const double n = std::ceil(f.sweep_angle / std::max(angle, 1e-9));
  return static_cast<std::size_t>(std::clamp(n, 1.0, 1e9));
}

}  // namespace

std::variant<std::vector<FlatPiece>, ArcPiecesProblem> arc_pieces(const Point2& from,
                                                                  const Point2& to,
                                                                  const EllipticalArc& arc,
                                                                  const Rational& limit,
                                                                  std::size_t room) {
  std::optional<std::size_t> n;
  for (long bits = kFirstBits; bits <= kLastBits; bits *= 2) {
    const std::optional<ArcFrame> f = frame_of(from, to, arc, bits);
    if (!f) continue;
    if (!n) n = proposed_pieces(*f, limit);
    std::vector<FlatPiece> pieces;
    while (true) {
      if (*n > room) return ArcPiecesProblem{true, "more pieces than allowed"};
      const CutOutcome outcome = cut(*f, from, to, *n, limit, pieces);
      if (outcome == CutOutcome::done) return pieces;
      if (outcome == CutOutcome::uncertain) break;
      *n *= 2;
    }
  }
  return ArcPiecesProblem{false,
                          "the arc's shape cannot be decided at 4096 bits (its radii "
                          "reach its ends only just, or it nearly closes)"};
}

std::vector<Point2> arc_enclosure(const Point2& from, const Point2& to, const EllipticalArc& arc) {
  // The pieces at a coarse limit hold the arc; failing those, a box every point of the ellipse
  // lies in: the radii, scaled by at most |d| / min(rx, ry) where d is the half chord, bound the
  // distance from `from`.
  const Rational hx = abs(from.x - to.x) / 2, hy = abs(from.y - to.y) / 2;
  auto pieces = arc_pieces(from, to, arc, std::max(hx, hy) / 16, 4096);
  std::vector<Point2> out{from, to};
  if (auto* p = std::get_if<std::vector<FlatPiece>>(&pieces)) {
    for (const FlatPiece& piece : *p) out.insert(out.end(), piece.hull.begin(), piece.hull.end());
    return out;
  }
  const Rational stretch = (hx + hy) / std::min(arc.rx, arc.ry);
  const Rational r = std::max(arc.rx, arc.ry) * std::max(Rational(1), stretch);
  const Rational d = 2 * r;
  out.push_back({from.x - d, from.y - d});
  out.push_back({from.x + d, from.y + d});
  return out;
}

}  // namespace cagecheck::detail
