// The independent witness validator (docs/theory.md, "Over every orientation"): plain rationals and
// MPFR, no arrangements, no Minkowski sums. It must accept only motions that are really free; it
// shares with the planner nothing but the scene and the triangulation, which it checks itself.
#include <cagecheck/witness/witness_validator.hpp>

#include "geometry/certified_box.hpp"
#include "geometry/convex_overlap.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/tiling_check.hpp"
#include "geometry/triangulate.hpp"
#include "witness/contact_turn.hpp"
#include "witness/placed_boxes.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

namespace cagecheck {
namespace {

using detail::apart;
using detail::box_of;
using detail::CertifiedBox;
using detail::convex_interiors_overlap;
using detail::EnclosedPoint;
using detail::placed_boxes;
using detail::squared_distance_to_triangle;
using detail::upper;
using geom::orientation;
using geom::segments_intersect;
using geom::squared_distance_to_segment;

// Squared distance between two closed segments.
Rational segment_segment_squared(const Point2& a, const Point2& b, const Point2& c,
                                 const Point2& d) {
  if (segments_intersect(a, b, c, d)) return Rational(0);
  return std::min({squared_distance_to_segment(a, c, d), squared_distance_to_segment(b, c, d),
                   squared_distance_to_segment(c, a, b), squared_distance_to_segment(d, a, b)});
}

// Squared distance between a closed segment and a closed triangle.
Rational segment_triangle_squared(const Point2& a, const Point2& b, const Ring& t) {
  if (geom::side_of_ring(a, t) != geom::Side::Outside) return Rational(0);
  Rational best = segment_segment_squared(a, b, t[0], t[1]);
  for (int i = 1; i < 3; ++i)
    best = std::min(best, segment_segment_squared(a, b, t[i], t[(i + 1) % 3]));
  return best;
}

// Squared distance between two closed convex polygons.
Rational polygon_polygon_squared(const Ring& p, const Ring& q) {
  if (geom::side_of_ring(p[0], q) != geom::Side::Outside ||
      geom::side_of_ring(q[0], p) != geom::Side::Outside) {
    return Rational(0);
  }
  Rational best = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) {
      const Rational d =
          segment_segment_squared(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]);
      if (best < 0 || d < best) best = d;
    }
  }
  return best;
}

// Convex hull (counter-clockwise) of a few points: Andrew's monotone chain, exact.
Ring convex_hull(std::vector<Point2> points) {
  std::sort(points.begin(), points.end(), [](const Point2& u, const Point2& v) {
    return u.x < v.x || (u.x == v.x && u.y < v.y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Ring hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && orientation(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && orientation(hull[k - 2], hull[k - 1], points[i - 1]) <= 0) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// R then U: the exact product rotation (angle bounds unused here).
ExactRotation compose(const ExactRotation& r, const ExactRotation& u) {
  return ExactRotation{r.cos * u.cos - r.sin * u.sin, r.sin * u.cos + r.cos * u.sin};
}

// Where the tangents to the circle about the origin at q and q' meet (|q| = |q'|, not parallel):
// y . q = y . q' = |q|^2.
Point2 tangents_meet(const Point2& q, const Point2& r) {
  const Rational s = q.x * q.x + q.y * q.y;
  const Rational det = q.x * r.y - q.y * r.x;
  return Point2{s * (r.y - q.y) / det, s * (q.x - r.x) / det};
}

// An exact rotation strictly between the identity and `turn` (angle in (0, pi/2) either way
// round), near half of it, or none.
std::optional<ExactRotation> half_turn_of(const ExactRotation& turn) {
  const double angle = std::atan2(to_double(turn.sin), to_double(turn.cos));
  if (!(std::abs(angle) > 1e-12)) return std::nullopt;
  const ExactRotation h = rotation_near(angle / 2, std::clamp(std::abs(angle) / 16, 1e-15, 0.1));
  // Same side as the turn and not past it (both within a quarter turn: compare tangents).
  const bool same_side = (turn.sin > 0) == (h.sin > 0) && h.sin != 0 && h.cos > 0;
  const bool inside =
      turn.sin > 0 ? h.sin * turn.cos < turn.sin * h.cos : h.sin * turn.cos > turn.sin * h.cos;
  if (!same_side || !inside) return std::nullopt;
  return h;
}

// RAII MPFR number.
struct Big {
  mpfr_t v;
  Big() { mpfr_init2(v, 160); }
  ~Big() { mpfr_clear(v); }
  Big(const Big&) = delete;
  Big& operator=(const Big&) = delete;
};

// Rigorous enclosure [lo, hi] of the angle of an exact rotation, shifted by the multiple of 2 pi
// that brings it nearest `theta`; false when theta is not within 1e-6 of such an angle.
bool angle_interval(const ExactRotation& r, double theta, Big& lo, Big& hi) {
  Big s, c, pi_lo, pi_hi, turns;
  // The rotation's components rounded to 160 bits move its angle by < 1e-45; widen by 1e-40.
  mpfr_set_q(s.v, r.sin.get_mpq_t(), MPFR_RNDN);
  mpfr_set_q(c.v, r.cos.get_mpq_t(), MPFR_RNDN);
  mpfr_atan2(lo.v, s.v, c.v, MPFR_RNDD);
  mpfr_atan2(hi.v, s.v, c.v, MPFR_RNDU);
  mpfr_sub_d(lo.v, lo.v, 1e-40, MPFR_RNDD);
  mpfr_add_d(hi.v, hi.v, 1e-40, MPFR_RNDU);
  const double base = mpfr_get_d(lo.v, MPFR_RNDN);
  const long k = std::lround((theta - base) / (2 * M_PI));
  mpfr_const_pi(pi_lo.v, MPFR_RNDD);
  mpfr_const_pi(pi_hi.v, MPFR_RNDU);
  mpfr_mul_si(turns.v, k >= 0 ? pi_lo.v : pi_hi.v, 2 * k, MPFR_RNDD);
  mpfr_add(lo.v, lo.v, turns.v, MPFR_RNDD);
  mpfr_mul_si(turns.v, k >= 0 ? pi_hi.v : pi_lo.v, 2 * k, MPFR_RNDU);
  mpfr_add(hi.v, hi.v, turns.v, MPFR_RNDU);
  return std::abs(mpfr_get_d(lo.v, MPFR_RNDN) - theta) < 1e-6;
}

// An upper bound, as a rational, on max |phi - angle| over the enclosure [lo, hi].
Rational angle_distance_upper(double phi, const Big& lo, const Big& hi) {
  Big a, b, m;
  mpfr_set_d(m.v, phi, MPFR_RNDN);
  mpfr_sub(a.v, m.v, lo.v, MPFR_RNDU);
  mpfr_sub(b.v, hi.v, m.v, MPFR_RNDU);
  mpfr_abs(a.v, a.v, MPFR_RNDU);
  mpfr_abs(b.v, b.v, MPFR_RNDU);
  mpfr_max(a.v, a.v, b.v, MPFR_RNDU);
  mpq_class q;
  mpfr_get_q(q.get_mpq_t(), a.v);
  return q;
}

}  // namespace

struct WitnessValidator::Impl {
  Impl(const Scene& scene, const std::optional<Rational>& threshold)
      : scene_(scene), threshold_(threshold) {
    const PolygonWithHoles body = geom::body_frame(scene.object, scene.reference);
    // The validator's own triangulation (no CGAL), checked before use: a polygon it cannot
    // triangulate, or triangles that do not tile it, make every witness fail, never pass.
    try {
      body_ = detail::ear_clipped_triangles(body);
      problem_ = detail::tiling_problem(body, body_);
    } catch (const std::runtime_error& e) {
      problem_ = e.what();
    }
    if (!problem_.empty()) problem_ = "the object's triangulation is wrong: " + problem_;
    for (const Ring& t : body_) {
      body_enclosures_.emplace_back();
      for (const Point2& v : t) body_enclosures_.back().push_back(EnclosedPoint::of(v));
    }
    for (std::size_t j = 0; j < scene.obstacles.size() && problem_.empty(); ++j) {
      const PolygonWithHoles o{scene.obstacles[j].vertices, {}};
      try {
        obstacles_.push_back(detail::ear_clipped_triangles(o));
      } catch (const std::runtime_error& e) {
        problem_ = "obstacles[" + std::to_string(j) + "]: " + e.what();
        break;
      }
      obstacle_boxes_.emplace_back();
      for (const Ring& t : obstacles_.back()) obstacle_boxes_.back().push_back(box_of(t));
      const std::string p = detail::tiling_problem(o, obstacles_.back());
      if (!p.empty())
        problem_ = "the triangulation of obstacles[" + std::to_string(j) + "] is wrong: " + p;
    }
    Rational rho2 = 0;
    for (const Point2& p : body.outer) rho2 = std::max(rho2, Rational(p.x * p.x + p.y * p.y));
    rho_ = detail::sqrt_upper(rho2);
  }

  WitnessCheck check(const EscapeWitness& w) const {
    if (const WitnessCheck legs = check_path(w); !legs.valid) return legs;
    return check_end(w.poses.back());
  }

  // Everything but the end: the start, exact rotations, every leg.
  WitnessCheck check_path(const EscapeWitness& w) const {
    if (!problem_.empty()) return fail(problem_);
    if (w.poses.empty()) return fail("the witness has no poses");
    if (w.splits.size() + 1 != w.poses.size())
      return fail("the witness needs one split entry per leg");
    const WitnessPose& first = w.poses.front();
    if (!(first.position == scene_.reference) || first.rotation.cos != 1 ||
        first.rotation.sin != 0 || first.theta != 0) {
      return fail("the witness does not start at the file's pose");
    }
    for (const WitnessPose& p : w.poses) {
      if (p.rotation.cos * p.rotation.cos + p.rotation.sin * p.rotation.sin != 1)
        return fail("a pose's rotation is not exact");
    }
    PoseMemo memo(w.poses.size());
    for (std::size_t i = 0; i + 1 < w.poses.size(); ++i) {
      const std::string problem = check_leg(w, i, memo);
      if (!problem.empty()) return fail("leg " + std::to_string(i) + ": " + problem);
    }
    return WitnessCheck{true, {}};
  }

  const Scene& scene_;
  std::optional<Rational> threshold_;
  std::vector<Ring> body_;
  std::vector<std::vector<EnclosedPoint>> body_enclosures_;  // of body_'s corners
  std::vector<std::vector<Ring>> obstacles_;
  std::vector<std::vector<CertifiedBox>> obstacle_boxes_;  // of obstacles_, for the cull
  Rational rho_;
  std::string problem_;

  static WitnessCheck fail(std::string why) { return WitnessCheck{false, std::move(why)}; }

  // What a pose costs to establish (the placed object, the enclosure of its angle) is worked out
  // once per pose: consecutive rotation legs of a turn share their poses.
  // The object at a pose: certified boxes of its triangles, made in interval arithmetic from the
  // body frame, and each triangle placed exactly only when a cull by its box leaves a test to
  // decide (most are culled: a 300-triangle outline meets a robot with a few).
  struct PlacedObject {
    ExactRotation rotation;
    Point2 at;
    std::vector<CertifiedBox> boxes;
    mutable std::vector<std::optional<Ring>> exact;  // a cache, filled by triangle()
  };
  struct AngleEnclosure {
    Big lo, hi;
    bool matches = false;
  };
  struct PoseMemo {
    explicit PoseMemo(std::size_t poses) : placed(poses), angles(poses) {}
    std::vector<std::optional<PlacedObject>> placed;
    std::vector<std::unique_ptr<AngleEnclosure>> angles;
  };

  PlacedObject place(const ExactRotation& r, const Point2& at) const {
    PlacedObject out{r, at, placed_boxes(body_enclosures_, r, at), {}};
    out.exact.resize(body_.size());
    return out;
  }

  // Triangle k of the object placed at its pose, exact.
  const Ring& triangle(const PlacedObject& placed, std::size_t k) const {
    std::optional<Ring>& slot = placed.exact[k];
    if (!slot) slot = detail::placed(body_[k], placed.rotation, placed.at);
    return *slot;
  }

  const PlacedObject& placed_at(const WitnessPose& pose, std::size_t index, PoseMemo& memo) const {
    std::optional<PlacedObject>& slot = memo.placed[index];
    if (!slot) slot = place(pose.rotation, pose.position);
    return *slot;
  }

  const AngleEnclosure& angle_of(const WitnessPose& pose, std::size_t index, PoseMemo& memo) const {
    std::unique_ptr<AngleEnclosure>& slot = memo.angles[index];
    if (!slot) {
      slot = std::make_unique<AngleEnclosure>();
      slot->matches = angle_interval(pose.rotation, pose.theta, slot->lo, slot->hi);
    }
    return *slot;
  }

  std::string check_leg(const EscapeWitness& w, std::size_t i, PoseMemo& memo) const {
    const WitnessPose& a = w.poses[i];
    const WitnessPose& b = w.poses[i + 1];
    const double split = w.splits[i];
    const bool same_rotation = a.rotation.cos == b.rotation.cos && a.rotation.sin == b.rotation.sin;
    const bool same_place = a.position == b.position;
    if (same_rotation) {
      if (same_place) return {};
      if (std::abs(a.theta - b.theta) > 1e-9) return "a translation changes the angle label";
      return check_translation(placed_at(a, i, memo), a.position, b.position);
    }
    if (!same_place) return "the leg both translates and rotates";
    if (!std::isfinite(split)) return "a rotation leg has no split angle";
    return check_rotation(w, i, memo);
  }

  // The object placed at `from` translates to `to`.
  std::string check_translation(const PlacedObject& placed, const Point2& from,
                                const Point2& to) const {
    const std::vector<CertifiedBox>& boxes = placed.boxes;
    const Point2 v{to.x - from.x, to.y - from.y};
    for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
      const Robot& robot = scene_.robots[i];
      // The object swept along v meets the disc iff the disc's centre swept along -v meets the
      // object: distance from the segment [c - v, c] to the placed object.
      const Point2 back{robot.center.x - v.x, robot.center.y - v.y};
      const CertifiedBox path = box_of(back, robot.center);
      const double radius = upper(robot.radius);
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        if (apart(boxes[k], path, radius)) continue;
        const Ring& t = triangle(placed, k);
        if (detail::beyond_line(back, robot.center, t, radius)) continue;
        if (segment_triangle_squared(back, robot.center, t) < robot.radius * robot.radius) {
          return "the translation brings the object into robots[" + std::to_string(i) + "]";
        }
      }
    }
    for (std::size_t j = 0; j < obstacles_.size(); ++j) {
      for (std::size_t m = 0; m < boxes.size(); ++m) {
        const Ring& t = triangle(placed, m);
        std::vector<Point2> corners(t.begin(), t.end());
        for (const Point2& p : t) corners.push_back(Point2{p.x + v.x, p.y + v.y});
        const Ring swept = convex_hull(corners);
        const CertifiedBox swept_box = box_of(swept);
        for (std::size_t k = 0; k < obstacles_[j].size(); ++k) {
          if (apart(swept_box, obstacle_boxes_[j][k], 0)) continue;
          if (convex_interiors_overlap(swept, obstacles_[j][k])) {
            return "the translation brings the object into obstacles[" + std::to_string(j) + "]";
          }
        }
      }
    }
    return {};
  }

  std::string check_rotation(const EscapeWitness& w, std::size_t i, PoseMemo& memo) const {
    const WitnessPose& a = w.poses[i];
    const WitnessPose& b = w.poses[i + 1];
    const AngleEnclosure& angle_a = angle_of(a, i, memo);
    const AngleEnclosure& angle_b = angle_of(b, i + 1, memo);
    if (!angle_a.matches || !angle_b.matches)
      return "an angle label does not match its exact rotation";
    // Every angle between the two lies within |split - angle(R_a)| of angle(R_a) on one side of
    // the split and within |angle(R_b) - split| of angle(R_b) on the other.
    const double split = w.splits[i];
    const Rational eps_a = rho_ * angle_distance_upper(split, angle_a.lo, angle_a.hi);
    const Rational eps_b = rho_ * angle_distance_upper(split, angle_b.lo, angle_b.hi);
    const PlacedObject& placed_a = placed_at(a, i, memo);
    const PlacedObject& placed_b = placed_at(b, i + 1, memo);
    const double phi = b.theta - a.theta;
    const ExactRotation turn{a.rotation.cos * b.rotation.cos + a.rotation.sin * b.rotation.sin,
                             a.rotation.cos * b.rotation.sin - a.rotation.sin * b.rotation.cos};
    // The exact rules need the labels' turn to be the relative rotation's own: under a quarter
    // turn, the same way round.
    const bool exact_turn_usable = std::abs(phi) < M_PI / 2 - 1e-6 && turn.cos > 0 &&
                                   ((phi > 0 && turn.sin > 0) || (phi < 0 && turn.sin < 0));
    // Obstacles: at least eps_a from the object at R_a and eps_b at R_b (eps = 0: no overlap),
    // or else the swept corners' triangles clear of them (a turn the planner proved free with
    // the object's swept hull keeps less clearance than rho times the angle).
    std::string obstacle_problem = obstacle_clearance(placed_a, eps_a);
    if (obstacle_problem.empty()) obstacle_problem = obstacle_clearance(placed_b, eps_b);
    if (!obstacle_problem.empty() &&
        !(exact_turn_usable && turn_clear_of_obstacles(a.position, a.rotation, turn, 8)))
      return obstacle_problem;
    // Robots: each at least r + eps_a and r + eps_b away at the two ends; a turn out of (or
    // into) a contact has no clearance to spare, so a robot that fails that is followed exactly
    // along the turn instead (contact_turn.hpp).
    for (std::size_t k = 0; k < scene_.robots.size(); ++k) {
      if (robot_clear(placed_a, k, eps_a) && robot_clear(placed_b, k, eps_b)) continue;
      const Robot& robot = scene_.robots[k];
      const Point2 v{robot.center.x - a.position.x, robot.center.y - a.position.y};
      // The centre in the body frame of pose a: R_a^T (c - p).
      const Point2 centre{a.rotation.cos * v.x + a.rotation.sin * v.y,
                          -a.rotation.sin * v.x + a.rotation.cos * v.y};
      if (exact_turn_usable && robot_turn_clear(centre, robot.radius, turn, 8)) continue;
      return "turning in place brings the object into robots[" + std::to_string(k) + "]";
    }
    return {};
  }

  // The object at `at` turning from `start` by `turn` (an exact rotation within a quarter turn,
  // the labels' way round) stays off every obstacle: each corner's arc lies in the triangle of
  // its two ends and where the tangents there meet, so each body triangle stays in the hull of
  // its corners' triangles (docs/theory.md, "Rotation cores"); a hull that meets an obstacle is
  // tried again on the two halves of the turn, down to `depth` halvings.
  bool turn_clear_of_obstacles(const Point2& at, const ExactRotation& start,
                               const ExactRotation& turn, int depth) const {
    const ExactRotation end = compose(start, turn);
    bool clear = true;
    for (const Ring& t : body_) {
      std::vector<Point2> corners;
      for (const Point2& v : t) {
        const Point2 q = start.apply(v);
        const Point2 r = end.apply(v);
        corners.push_back(Point2{at.x + q.x, at.y + q.y});
        corners.push_back(Point2{at.x + r.x, at.y + r.y});
        if (v.x != 0 || v.y != 0) {
          const Point2 m = tangents_meet(q, r);
          corners.push_back(Point2{at.x + m.x, at.y + m.y});
        }
      }
      const Ring swept = convex_hull(corners);
      const CertifiedBox swept_box = box_of(swept);
      for (std::size_t j = 0; j < obstacles_.size() && clear; ++j) {
        for (std::size_t k = 0; k < obstacles_[j].size() && clear; ++k) {
          if (apart(swept_box, obstacle_boxes_[j][k], 0)) continue;
          clear = !convex_interiors_overlap(swept, obstacles_[j][k]);
        }
      }
      if (!clear) break;
    }
    if (clear) return true;
    if (depth == 0) return false;
    const std::optional<ExactRotation> half = half_turn_of(turn);
    if (!half) return false;
    const ExactRotation rest = compose(half->inverse(), turn);  // U / H
    return turn_clear_of_obstacles(at, start, *half, depth - 1) &&
           turn_clear_of_obstacles(at, compose(start, *half), rest, depth - 1);
  }

  // The exact rule for a robot (contact_turn.hpp) on the whole turn, or else on its two halves
  // (an exact rotation strictly between, near half of it: the Bernstein bounds tighten on a
  // shorter turn), down to `depth` halvings. `centre`: the robot's centre in the body frame at
  // the turn's start.
  bool robot_turn_clear(const Point2& centre, const Rational& radius, const ExactRotation& turn,
                        int depth) const {
    if (detail::turn_keeps_clear(body_, centre, radius, turn)) return true;
    if (depth == 0) return false;
    const std::optional<ExactRotation> half = half_turn_of(turn);
    if (!half) return false;
    const ExactRotation back{half->cos, -half->sin};
    return robot_turn_clear(centre, radius, *half, depth - 1) &&
           robot_turn_clear(back.apply(centre), radius, compose(back, turn), depth - 1);
  }

  bool robot_clear(const PlacedObject& placed, std::size_t i, const Rational& eps) const {
    const Robot& robot = scene_.robots[i];
    const Rational need = (robot.radius + eps) * (robot.radius + eps);
    const CertifiedBox centre = box_of(robot.center, robot.center);
    const double clearance = upper(robot.radius + eps);
    for (std::size_t k = 0; k < placed.boxes.size(); ++k) {
      if (apart(placed.boxes[k], centre, clearance)) continue;
      if (squared_distance_to_triangle(robot.center, triangle(placed, k)) < need) return false;
    }
    return true;
  }

  std::string obstacle_clearance(const PlacedObject& placed, const Rational& eps) const {
    const double eps_up = upper(eps);
    for (std::size_t j = 0; j < obstacles_.size(); ++j) {
      for (std::size_t k = 0; k < placed.boxes.size(); ++k) {
        for (std::size_t m = 0; m < obstacles_[j].size(); ++m) {
          if (apart(placed.boxes[k], obstacle_boxes_[j][m], eps_up)) continue;
          const Ring& t = triangle(placed, k);
          const Ring& o = obstacles_[j][m];
          if (detail::convex_apart(t, o, eps_up)) continue;  // proven in doubles: clear
          const bool clash =
              eps == 0 ? convex_interiors_overlap(t, o) : polygon_polygon_squared(t, o) < eps * eps;
          if (clash)
            return "turning in place brings the object into obstacles[" + std::to_string(j) + "]";
        }
      }
    }
    return {};
  }

  WitnessCheck check_end(const WitnessPose& last) const {
    const Rational dx = last.position.x - scene_.reference.x;
    const Rational dy = last.position.y - scene_.reference.y;
    const Rational d2 = dx * dx + dy * dy;
    if (threshold_) {
      if (d2 > *threshold_ * *threshold_) return WitnessCheck{true, {}};
      return fail("the last pose is not farther than the threshold from the start");
    }
    // M: a radius about the start holding every robot and obstacle.
    Rational m = 0;
    for (const Robot& r : scene_.robots) {
      const Rational cx = r.center.x - scene_.reference.x;
      const Rational cy = r.center.y - scene_.reference.y;
      m = std::max(m, Rational(detail::sqrt_upper(cx * cx + cy * cy) + r.radius));
    }
    for (const Obstacle& o : scene_.obstacles) {
      for (const Point2& p : o.vertices) {
        const Rational px = p.x - scene_.reference.x;
        const Rational py = p.y - scene_.reference.y;
        m = std::max(m, detail::sqrt_upper(px * px + py * py));
      }
    }
    const Rational reach = m + rho_;
    if (d2 > reach * reach) return WitnessCheck{true, {}};
    return fail("the last pose is not beyond every robot and obstacle (M + rho)");
  }
};

WitnessValidator::WitnessValidator(const Scene& scene, const std::optional<Rational>& threshold)
    : impl_(std::make_unique<Impl>(scene, threshold)) {}

bool WitnessValidator::ends_escape(const WitnessPose& pose) const {
  return impl_->check_end(pose).valid;
}

WitnessCheck WitnessValidator::check_path(const EscapeWitness& witness) const {
  return impl_->check_path(witness);
}
WitnessValidator::~WitnessValidator() = default;

WitnessCheck WitnessValidator::check(const EscapeWitness& witness) const {
  return impl_->check(witness);
}

bool WitnessValidator::translation_clear(const ExactRotation& rotation, const Point2& from,
                                         const Point2& to) const {
  return impl_->problem_.empty() &&
         impl_->check_translation(impl_->place(rotation, from), from, to).empty();
}

WitnessCheck validate_witness(const Scene& scene, const EscapeWitness& witness,
                              const std::optional<Rational>& threshold) {
  return WitnessValidator(scene, threshold).check(witness);
}

}  // namespace cagecheck
