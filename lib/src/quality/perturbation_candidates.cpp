// The perturbations `margin` tries for its upper bound: see perturbation_candidates.hpp.
#include "quality/perturbation_candidates.hpp"

#include "geometry/ring_geometry.hpp"
#include "quality/tightest_pose.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cagecheck::detail {
namespace {

// The rational vector on a grid of 2^-20 nearest (x, y) (of length about 1 at most), shortened
// until its length is at most 1 exactly: doubles only choose it.
Point2 grid_direction(double x, double y) {
  constexpr double kGrid = 1048576;
  Point2 u{Rational(std::round(x * kGrid) / kGrid), Rational(std::round(y * kGrid) / kGrid)};
  const Rational shrink(1048575, 1048576);
  while (u.x * u.x + u.y * u.y > 1) u = Point2{u.x * shrink, u.y * shrink};
  return u;
}

// A rational vector of length at most 1 near the direction (x, y).
Point2 unit_direction(double x, double y) {
  const double n = std::hypot(x, y);
  if (!(n > 0)) return Point2{Rational(1), Rational(0)};
  return grid_direction(x / n, y / n);
}

Point2 outward(const Scene& scene, const Robot& r) {
  return unit_direction(to_double(r.center.x - scene.reference.x),
                        to_double(r.center.y - scene.reference.y));
}

}  // namespace

Scene moved(const Scene& scene, const Directions& d, const Rational& delta) {
  Scene out = scene;
  for (std::size_t i = 0; i < out.robots.size(); ++i) {
    out.robots[i].center =
        Point2{out.robots[i].center.x + delta * d[i].x, out.robots[i].center.y + delta * d[i].y};
  }
  return out;
}

void append_single_moves(std::vector<Directions>& out, const Scene& scene, std::size_t i) {
  const std::size_t n = scene.robots.size();
  Directions away(n, Point2{Rational(0), Rational(0)});
  away[i] = outward(scene, scene.robots[i]);
  out.push_back(away);
  for (int k = 0; k < 8; ++k) {
    Directions one(n, Point2{Rational(0), Rational(0)});
    one[i] = unit_direction(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
    out.push_back(one);
  }
}

namespace {

// Each robot with its two nearest neighbours, pairs moved straight apart, the narrowest gap
// between discs last: widening a gap by 2 delta takes both its robots moved by delta, the
// cheapest break of a ring whose widest gap is too narrow for the object.
void append_pair_moves(std::vector<Directions>& out, const Scene& scene) {
  const std::size_t n = scene.robots.size();
  struct Pair {
    double gap;
    std::size_t i, j;
  };
  std::vector<Pair> pairs;
  const auto gap = [&](std::size_t i, std::size_t j) {
    const Robot& a = scene.robots[i];
    const Robot& b = scene.robots[j];
    return std::hypot(to_double(a.center.x - b.center.x), to_double(a.center.y - b.center.y)) -
           to_double(a.radius + b.radius);
  };
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> others;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) others.push_back(j);
    std::sort(others.begin(), others.end(),
              [&](std::size_t a, std::size_t b) { return gap(i, a) < gap(i, b); });
    for (std::size_t k = 0; k < std::min<std::size_t>(2, others.size()); ++k) {
      const std::size_t j = others[k];
      if (std::none_of(pairs.begin(), pairs.end(), [&](const Pair& p) {
            return (p.i == i && p.j == j) || (p.i == j && p.j == i);
          }))
        pairs.push_back(Pair{gap(i, j), i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.gap > b.gap; });
  for (const Pair& p : pairs) {
    Directions d(n, Point2{Rational(0), Rational(0)});
    const Point2& a = scene.robots[p.i].center;
    const Point2& b = scene.robots[p.j].center;
    d[p.i] = unit_direction(to_double(a.x - b.x), to_double(a.y - b.y));
    d[p.j] = Point2{-d[p.i].x, -d[p.i].y};
    out.push_back(d);
  }
}

// The robots split in two by a line through the reference point and each gap between robots
// neighbouring in angle about it (`count` gaps at most, the widest first), each robot moved
// straight away from the line. Moving a pair apart opens their gap only until one of them
// reaches its other neighbour; a dense ring (fig. 10: twenty robots 0.45 apart around a star 1.7
// wide) opens only when whole halves of it move apart.
void append_split_moves(std::vector<Directions>& out, const Scene& scene, std::size_t count) {
  const std::size_t n = scene.robots.size();
  if (n < 3) return;
  const auto rel = [&](std::size_t i) {
    return std::pair{to_double(scene.robots[i].center.x - scene.reference.x),
                     to_double(scene.robots[i].center.y - scene.reference.y)};
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::atan2(rel(a).second, rel(a).first) < std::atan2(rel(b).second, rel(b).first);
  });
  struct Split {
    double gap, nx, ny;  // the gap's width, the line's normal
  };
  std::vector<Split> splits;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k], j = order[(k + 1) % n];
    const auto [ax, ay] = rel(i);
    const auto [bx, by] = rel(j);
    const double mx = ax + bx, my = ay + by;  // the line runs through the gap's middle
    const double len = std::hypot(mx, my);
    if (!(len > 0)) continue;
    const Robot& a = scene.robots[i];
    const Robot& b = scene.robots[j];
    splits.push_back(
        Split{std::hypot(ax - bx, ay - by) - to_double(a.radius + b.radius), -my / len, mx / len});
  }
  std::stable_sort(splits.begin(), splits.end(),
                   [](const Split& a, const Split& b) { return a.gap > b.gap; });
  for (std::size_t k = 0; k < std::min(count, splits.size()); ++k) {
    Directions d;
    for (std::size_t i = 0; i < n; ++i) {
      const auto [x, y] = rel(i);
      const double side = x * splits[k].nx + y * splits[k].ny >= 0 ? 1.0 : -1.0;
      d.push_back(unit_direction(side * splits[k].nx, side * splits[k].ny));
    }
    out.push_back(d);
  }
}

}  // namespace

std::vector<Directions> candidate_perturbations(const Scene& scene, bool first_round) {
  std::vector<Directions> out;
  append_pair_moves(out, scene);
  Directions all;
  for (const Robot& r : scene.robots) all.push_back(outward(scene, r));
  out.push_back(all);
  append_split_moves(out, scene, first_round ? 2 : scene.robots.size());
  if (first_round) return out;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) append_single_moves(out, scene, i);
  return out;
}

std::optional<Directions> clearing_moves(const Scene& scene, const EscapeWitness& witness) {
  const std::vector<RobotApproach> closest = closest_approaches(scene, witness);
  double deepest = 0;
  for (const RobotApproach& a : closest) deepest = std::max(deepest, -a.gap);
  if (!(deepest > 0)) return std::nullopt;
  Directions d;
  for (const RobotApproach& a : closest) {
    if (!(a.gap < 0)) {
      d.push_back(Point2{Rational(0), Rational(0)});
      continue;
    }
    // The share of the deepest cut, on a grid of 1/1024 rounded up (at most 1: the length
    // stays at most 1 exactly).
    Rational share(static_cast<long>(std::ceil(-a.gap / deepest * 1024)), 1024);
    share.canonicalize();
    const Point2 u = unit_direction(a.dx, a.dy);
    d.push_back(Point2{u.x * share, u.y * share});
  }
  return d;
}

std::optional<std::pair<Directions, Rational>> moves_off_escape(const Scene& scene,
                                                                const EscapeWitness& witness,
                                                                double target) {
  const auto offsets = clearing_offsets(scene, witness, target);
  if (!offsets) return std::nullopt;
  double largest = 0;
  for (const auto& [x, y] : *offsets) largest = std::max(largest, std::hypot(x, y));
  if (!(largest > 0)) return std::nullopt;
  // The size rounded up on a grid of 2^-24 (short exact numbers), each direction the offset
  // over it (grid_direction).
  constexpr double kGrid = 16777216;
  Rational delta(mpz_class(std::to_string(static_cast<long long>(std::ceil(largest * kGrid)))),
                 mpz_class(16777216));
  delta.canonicalize();
  const double size = to_double(delta);
  Directions d;
  for (const auto& [x, y] : *offsets) {
    d.push_back(grid_direction(x / size, y / size));
  }
  return std::pair{std::move(d), std::move(delta)};
}

bool moves_clear_of_object(const Scene& scene, const Directions& d, const Rational& delta) {
  // The scene is valid, so each robot starts outside the object's interior; a swept disc that
  // reaches inside must cross the boundary, so nearness to the edges decides.
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    if (d[i].x == 0 && d[i].y == 0) continue;
    const Robot& r = scene.robots[i];
    const Point2 to{r.center.x + delta * d[i].x, r.center.y + delta * d[i].y};
    if (geom::squared_distance_to_boundary(r.center, to, scene.object) < r.radius * r.radius)
      return false;
  }
  return true;
}

}  // namespace cagecheck::detail
