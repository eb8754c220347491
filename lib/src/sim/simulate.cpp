// The controllers' simulation loop (docs/simulation.md). First-order robots (x' = u, the paper's
// assumption 5), u the sum of eqs. (4), (5) and k_spin (6), clipped to the speed limit, explicit
// Euler steps. Contacts are resolved by position: a robot that would overlap the object pushes
// it (the object only translates, and only when pushed: a quasi-static model of the paper's
// compliant contacts, without friction or rotation); robots that would overlap move apart. The
// state is kept on a 1e-6 grid, so each recorded frame is exactly the state simulated.
#include <cagecheck/sim/simulate.hpp>

#include "closure/float_model.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace cagecheck {
namespace {

constexpr double kGrid = 1e6;            // positions are multiples of 1 / kGrid
constexpr double kContactMargin = 1e-5;  // clearance kept between robots and the object
constexpr double kFormationGain = 2.0;   // transport: how fast robots return to their offsets
// A step moves a robot by at most its speed times dt, then contacts move it again: out of the
// object by at most the depth it went in, apart from a neighbour by at most half their overlap
// (each of which moved at most as far), a few times over. Measured: at most 1.31 times speed x
// dt (the paper's two experiments with the decentralized test, transport included, and the
// suite's simulations). Beyond this many times it is a bug of the contact model, and the
// simulation stops with an error instead of recording it.
constexpr double kStepAllowance = 8.0;

double on_grid(double v) {
  return std::round(v * kGrid) / kGrid;
}
Vec2 on_grid(Vec2 v) {
  return {on_grid(v.x), on_grid(v.y)};
}
Rational exact(double v) {
  Rational q(mpz_class(static_cast<long>(std::llround(v * kGrid))),
             mpz_class(static_cast<long>(kGrid)));
  q.canonicalize();
  return q;
}
Vec2 to_vec(const Point2& p) {
  return {to_double(p.x), to_double(p.y)};
}

// Nearest point of the object's outer boundary to p, and whether p is inside the object.
struct Nearest {
  Vec2 point;
  double distance;
  bool inside;
};

Nearest nearest_on(const std::vector<Vec2>& ring, Vec2 p) {
  Nearest out{{}, HUGE_VAL, detail::inside_ring(p, ring)};
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 c = detail::closest_on_segment(p, ring[j], ring[i]);
    const double dist = norm(p - c);
    if (dist < out.distance) {
      out.point = c;
      out.distance = dist;
    }
  }
  return out;
}

std::uint64_t next(std::uint64_t& state) {  // splitmix64: the same numbers on every platform
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t& state, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(next(state) >> 11) * 0x1p-53;
}

class Simulation {
 public:
  Simulation(const Scene& start, const SimOptions& options) : start_(start), options_(options) {
    const ControllerParams& c = options.controller;
    if (c.k < 1) throw std::invalid_argument("the exponent k must be at least 1");
    if (!(options.dt > 0) || options.steps < 0 || options.test_every < 1)
      throw std::invalid_argument(
          "dt must be positive, steps non-negative and test_every at least 1");
    if (!(c.gain > 0)) throw std::invalid_argument("the fields' gain must be positive");
    if (!(c.max_speed > 0) || c.beta_spin < 0 || c.standoff < 0 || c.sensor_range < 0 ||
        c.transport_speed < 0)
      throw std::invalid_argument(
          "speeds, beta_spin, standoff and sensor range must be non-negative (max speed positive)");
    // The curve of desired points needs rays from the centre that leave the object once: the
    // reference point must lie in the object's kernel (the paper's star-shaped assumption).
    const Ring& outer = start.object.outer;
    const bool ccw = geom::twice_signed_area(outer) > 0;
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const int side = geom::orientation(outer[i], outer[(i + 1) % outer.size()], start.reference);
      if ((ccw ? side : -side) < 0)
        throw std::invalid_argument(
            "the object is not star-shaped about its reference point (the controllers' curve p_d "
            "needs it)");
    }
    centre0_ = to_vec(start.reference);
    for (const Point2& p : outer) body_.push_back(to_vec(p) - centre0_);
    if (!options.scatter) refuse_robots_in_holes(start);
    if (options.scatter) {
      scatter(*options.scatter);
    } else {
      for (const Robot& r : start.robots) {
        positions_.push_back(on_grid(to_vec(r.center)));
        radii_.push_back(r.radius);
      }
    }
    if (positions_.empty())
      throw std::invalid_argument("the scene has no robots to simulate (give robots or --scatter)");
    spinning_.assign(positions_.size(), false);
    const double n = static_cast<double>(positions_.size());
    for (const Rational& r : radii_) {
      const double radius = to_double(r);
      if (!curves_.count(radius))
        curves_.emplace(radius, StandoffCurve(body_, radius + c.standoff));
    }
    // P_d = S(p_d) / n (section 2.2); with mixed radii, the mean of the robots' curves.
    for (const Rational& r : radii_) separation_ += curves_.at(to_double(r)).length() / n / n;
    sensor_range_ = c.sensor_range > 0 ? c.sensor_range : separation_;
    separate_robots();
    for (Vec2& p : positions_) p = on_grid(p);
  }

  Trajectory run(const std::function<void(int)>& progress) {
    Trajectory t;
    t.source = start_.source;
    t.options = options_;
    t.separation = separation_;
    t.sensor_range = sensor_range_;
    for (int step = 0;; ++step) {
      if (step % options_.test_every == 0 || step == options_.steps) {
        t.frames.push_back(test_and_record(step));
        start_drift();
        if (phase_ == SimPhase::Arrived || step == options_.steps) break;
      }
      advance();
      track_drift();
      if (progress) progress(step + 1);
    }
    return t;
  }

 private:
  void scatter(const Scatter& s) {
    // Uniformly in a box left of the object (Fig. 10: "starting from random positions on the
    // left side of the field"), robots not overlapping each other; deterministic for the seed.
    if (s.count < 1 || !(s.radius > 0))
      throw std::invalid_argument("scatter needs a positive count and radius");
    double rho = 0;
    for (const Vec2& v : body_) rho = std::max(rho, norm(v));
    const double side =
        std::max(4 * rho, 2 * s.radius * std::sqrt(static_cast<double>(s.count)) * 3);
    const double right = centre0_.x - 2 * rho - 2 * s.radius;
    std::uint64_t state = s.seed;
    for (int placed = 0, tries = 0; placed < s.count; ++tries) {
      if (tries > 100000)
        throw std::invalid_argument("cannot scatter that many robots without overlaps");
      const Vec2 p = on_grid(Vec2{uniform(state, right - side, right),
                                  uniform(state, centre0_.y - side / 2, centre0_.y + side / 2)});
      bool free = true;
      for (const Vec2& q : positions_) free = free && norm(p - q) > 2 * s.radius + kContactMargin;
      if (!free) continue;
      positions_.push_back(p);
      radii_.push_back(exact(s.radius));
      ++placed;
    }
  }

  // The fields (eqs. 4 and 5) pull every robot to a curve around the object's outside, and the
  // contact model keeps robots off its outer boundary: a robot in a hole could only be taken
  // out through the solid object (it once was, silently). Such scenes are refused, as objects
  // that are not star-shaped are.
  static void refuse_robots_in_holes(const Scene& start) {
    for (std::size_t i = 0; i < start.robots.size(); ++i) {
      for (const Ring& hole : start.object.holes) {
        if (geom::side_of_ring(start.robots[i].center, hole) != geom::Side::Inside) continue;
        throw std::invalid_argument(
            "robots[" + std::to_string(i) +
            "] is in a hole of the object: the controllers "
            "(eqs. 4-6) steer every robot to a curve around the object's outside, which a robot "
            "in a hole cannot reach without passing through the object; simulate robots outside "
            "it (verify and verify-trajectory take such scenes)");
      }
    }
  }

  Vec2 centre() const { return centre0_ + displacement_; }

  // A robot's centre relative to the object's reference point: the object is fixed in it.
  Vec2 relative(Vec2 p, Vec2 displacement) const { return p - (centre0_ + displacement); }

  // Whether a robot's centre going straight from `from` to `to` (both relative to the object)
  // meets the object's boundary: a centre never lies on it (the robot would overlap), so it
  // went through the object.
  bool through_object(Vec2 from, Vec2 to) const {
    for (std::size_t i = 0, j = body_.size() - 1; i < body_.size(); j = i++) {
      if (detail::segment_distance(from, to, body_[j], body_[i]) == 0) return true;
    }
    return false;
  }

  // The step's invariants, after the contacts are resolved: no robot moved farther than its speed
  // allows (with the contacts' share, kStepAllowance) or through the object. Either would record
  // a motion no robot can make: an error of the simulation, never a silent trajectory.
  void check_step(const std::vector<Vec2>& before, Vec2 displacement_before, int step) const {
    const double allowed = kStepAllowance * options_.controller.max_speed * options_.dt + 1e-5;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const double moved = norm(positions_[i] - before[i]);
      const bool through = through_object(relative(before[i], displacement_before),
                                          relative(positions_[i], displacement_));
      if (moved <= allowed && !through) continue;
      char what[256];
      std::snprintf(what, sizeof what,
                    "simulation error at step %d: robots[%zu] moved %.6g in one step (its speed "
                    "allows %.6g)%s; please report the scene and options",
                    step, i, moved, options_.controller.max_speed * options_.dt,
                    through ? ", through the object" : "");
      throw std::logic_error(what);
    }
  }

  std::vector<Vec2> object_ring() const {
    std::vector<Vec2> ring;
    const Vec2 c = centre();
    for (const Vec2& v : body_) ring.push_back(c + v);
    return ring;
  }

  // One Euler step of x' = u.
  void advance() {
    const ControllerParams& c = options_.controller;
    const Vec2 middle = centre();
    std::vector<Vec2> u(positions_.size());
    if (phase_ == SimPhase::Transport) {
      // The formation control of the paper's transport stage (its reference [4]; the paper gives
      // no formula, this one is ours): every robot keeps the offset it had from the object when
      // transport began, about a virtual centre that moves towards the goal while the object is
      // short of it. The object moves only when the robots push it.
      const Vec2 to_goal = *options_.goal - middle;
      const double d = norm(to_goal);
      const Vec2 v = d > 0 ? (std::min(c.transport_speed, d) / d) * to_goal : Vec2{};
      formation_centre_ = formation_centre_ + options_.dt * v;
      for (std::size_t i = 0; i < positions_.size(); ++i) {
        Vec2 f = v + kFormationGain * (formation_centre_ + offsets_[i] - positions_[i]);
        const double speed = norm(f);
        if (speed > c.max_speed) f = (c.max_speed / speed) * f;
        u[i] = f;
      }
    } else {
      for (std::size_t i = 0; i < positions_.size(); ++i) {
        const Vec2 p = positions_[i];
        const Vec2 from_centre = p - middle;
        const StandoffCurve& curve = curves_.at(to_double(radii_[i]));
        const Vec2 p_d = middle + curve.at(std::atan2(from_centre.y, from_centre.x));
        // Eqs. (4) and (5), scaled by the gain (a time scale: both are homogeneous of degree 2k
        // in length, so no choice of length unit changes their balance, only their speed).
        const Vec2 approach = approach_force(p, p_d, c.k);
        Vec2 f = approach;
        for (std::size_t j = 0; j < positions_.size(); ++j) {
          if (j != i) f = f + pair_force(p, positions_[j], separation_, c.k, sensor_range_);
        }
        f = c.gain * f;
        if (spinning_[i]) f = f + spin_force(approach, from_centre, c.beta_spin);
        const double speed = norm(f);
        if (speed > c.max_speed) f = (c.max_speed / speed) * f;
        u[i] = f;
      }
    }
    const std::vector<Vec2> before = positions_;
    const Vec2 displacement_before = displacement_;
    for (std::size_t i = 0; i < positions_.size(); ++i)
      positions_[i] = positions_[i] + options_.dt * u[i];
    resolve_contacts(before, displacement_before);
    check_step(before, displacement_before, step_);
    ++step_;
  }

  // During transport robots push the object out of their way (it translates); in the other
  // phases it stays put (its friction with the ground holds it against a touching robot). Then
  // robots move apart from each other, and a robot still too close to the object (squeezed, or
  // in the other phases) is moved out itself; one that cannot be (in a concave corner, moved out
  // of one edge into the next) goes back to where it was, so that every recorded scene is valid.
  void resolve_contacts(const std::vector<Vec2>& before, Vec2 displacement_before) {
    for (int pass = 0; pass < 8 && phase_ == SimPhase::Transport; ++pass) {
      bool moved = false;
      for (std::size_t i = 0; i < positions_.size(); ++i) {
        const double r = to_double(radii_[i]) + 2 * kContactMargin;
        const Nearest n = nearest_on(object_ring(), positions_[i]);
        if (!n.inside && n.distance >= r) continue;
        // Push along the contact normal (robot to nearest boundary point; reversed inside).
        Vec2 dir = n.point - positions_[i];
        const double len = norm(dir);
        if (len == 0) continue;
        dir = (1 / len) * dir;
        if (n.inside) dir = -1.0 * dir;
        displacement_ = displacement_ + (n.inside ? r + n.distance : r - n.distance) * dir;
        moved = true;
      }
      separate_robots();
      if (!moved) break;
    }
    separate_robots();
    displacement_ = on_grid(displacement_);
    const std::vector<Vec2> ring = object_ring();
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const double r = to_double(radii_[i]) + 2 * kContactMargin;
      for (int pass = 0; pass < 8; ++pass) {
        const Nearest n = nearest_on(ring, positions_[i]);
        if (!n.inside && n.distance >= r) break;
        Vec2 away = positions_[i] - n.point;
        const double len = norm(away);
        if (len == 0) break;
        away = (1 / len) * away;
        if (n.inside) away = -1.0 * away;
        positions_[i] = n.point + (r + kContactMargin) * away;
      }
      positions_[i] = on_grid(positions_[i]);
      const Nearest n = nearest_on(ring, positions_[i]);
      // Moved out on the far side of a thin part: back, as from a concave corner.
      const bool through = through_object(relative(before[i], displacement_before),
                                          relative(positions_[i], displacement_));
      if (n.inside || n.distance < r - kContactMargin || through) positions_[i] = before[i];
    }
  }

  void separate_robots() {
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      for (std::size_t j = i + 1; j < positions_.size(); ++j) {
        const double want = to_double(radii_[i] + radii_[j]) + 2 * kContactMargin;
        Vec2 d = positions_[j] - positions_[i];
        const double len = norm(d);
        if (len >= want) continue;
        d = len > 0 ? (1 / len) * d : Vec2{1, 0};
        const Vec2 half = (0.5 * (want - len) + kContactMargin) * d;
        positions_[i] = positions_[i] - half;
        positions_[j] = positions_[j] + half;
      }
    }
  }

  Scene exact_scene() const {
    Scene s = start_;
    const Rational dx = exact(displacement_.x), dy = exact(displacement_.y);
    for (Point2& p : s.object.outer) p = Point2{p.x + dx, p.y + dy};
    for (Ring& h : s.object.holes) {
      for (Point2& p : h) p = Point2{p.x + dx, p.y + dy};
    }
    s.reference = Point2{start_.reference.x + dx, start_.reference.y + dy};
    s.reference_given = true;
    s.robots.clear();
    for (std::size_t i = 0; i < positions_.size(); ++i)
      s.robots.push_back(Robot{Point2{exact(positions_[i].x), exact(positions_[i].y)}, radii_[i]});
    s.expected_verdict.clear();
    return s;
  }

  // The fastest robot's speed as moved since the previous test (not per step: a robot pressed into
  // a corner or between neighbours jitters in place); infinite at the first test.
  double speed_since_last_test(int step) {
    double fastest = HUGE_VAL;
    if (!last_tested_.empty() && step > last_test_step_) {
      fastest = 0;
      for (std::size_t i = 0; i < positions_.size(); ++i)
        fastest = std::max(fastest, norm(positions_[i] - last_tested_[i]) /
                                        ((step - last_test_step_) * options_.dt));
    }
    last_tested_ = positions_;
    last_test_step_ = step;
    return fastest;
  }

  // The phase the closure test's answer leads to (docs/simulation.md).
  void advance_phase(bool closed, double fastest) {
    switch (phase_) {
      case SimPhase::Approach:
        // The paper's step (a) runs to its end before the test is used (Fig. 3): the test
        // assumes a closed chain of robots around the object, which scattered robots are not.
        if (fastest < options_.settle_speed) phase_ = closed ? SimPhase::Closed : SimPhase::Search;
        break;
      case SimPhase::Search:
        if (closed) phase_ = SimPhase::Closed;
        break;
      case SimPhase::Closed:
        if (!closed) {
          phase_ = SimPhase::Search;
        } else if (options_.goal) {
          phase_ = SimPhase::Transport;
          formation_centre_ = centre();
          offsets_.clear();
          for (const Vec2& p : positions_) offsets_.push_back(p - formation_centre_);
        }
        break;
      case SimPhase::Transport:
        if (!closed) {
          phase_ = SimPhase::Search;
        } else if (norm(*options_.goal - centre()) <= options_.goal_tolerance) {
          phase_ = SimPhase::Arrived;
        }
        break;
      case SimPhase::Arrived:
        break;
    }
  }

  // Drift since the last frame: every state is on the grid, so its distance from the frame's
  // place is computed exactly, squared; the frame keeps a rational upper bound on its root.
  void start_drift() {
    drift_from_.clear();
    for (const Vec2& p : positions_) drift_from_.push_back(Point2{exact(p.x), exact(p.y)});
    drift_squared_.assign(positions_.size(), Rational(0));
  }
  void track_drift() {
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const Rational dx = exact(positions_[i].x) - drift_from_[i].x;
      const Rational dy = exact(positions_[i].y) - drift_from_[i].y;
      drift_squared_[i] = std::max(drift_squared_[i], Rational(dx * dx + dy * dy));
    }
  }
  std::vector<Rational> drift_since_last_frame() const {
    std::vector<Rational> out;
    for (const Rational& d2 : drift_squared_) out.push_back(detail::sqrt_upper(d2));
    return out;
  }

  // The controller's closure test on the current state, the phase it leads to, and the frame.
  SimFrame test_and_record(int step) {
    SimFrame frame;
    if (step > 0) frame.drift = drift_since_last_frame();
    frame.step = step;
    frame.time = step * options_.dt;
    frame.scene = exact_scene();
    bool closed = false;
    std::vector<bool> open_here(positions_.size(), true);
    if (options_.closure == ClosureTest::Exact) {
      const VerifyReport r = verify(frame.scene, options_.verify);
      frame.test_says = verdict_name(r.verdict);
      closed = proves_closure(r.verdict);
      open_here.assign(positions_.size(), !closed);
    } else {
      const DecentralReport r = decentralized_test(frame.scene, options_.decentral);
      frame.test_says = r.closed ? "closed" : "open";
      closed = r.closed;
      // Robot i sees its two pairs (with its predecessor and its successor): it spins unless
      // both are closed and the object is clear of it.
      const std::size_t n = r.robots.size();
      for (std::size_t k = 0; k < n; ++k) {
        const RobotResult& self = r.robots[k];
        const RobotResult& before = r.robots[(k + n - 1) % n];
        open_here[self.robot] = !(self.clear_of_object && self.pair.closed && before.pair.closed);
      }
    }
    advance_phase(closed, speed_since_last_test(step));
    if (phase_ == SimPhase::Search) {
      spinning_ = open_here;
    } else {
      spinning_.assign(positions_.size(), false);
    }
    frame.phase = phase_;
    frame.spinning = spinning_;
    // Named for pictures and messages: which run, which moment.
    char when[96];
    std::snprintf(when, sizeof when, "step %d (t = %.2f), %s", step, frame.time,
                  phase_name(phase_));
    frame.scene.name =
        (start_.name.empty() ? std::string("simulation") : start_.name) + ", " + when;
    return frame;
  }

  const Scene& start_;
  SimOptions options_;
  Vec2 centre0_;
  std::vector<Vec2> body_;  // the object's outer ring relative to its reference point
  std::vector<Vec2> positions_;
  std::vector<Point2> drift_from_;       // robot centres at the last frame, exact
  std::vector<Rational> drift_squared_;  // the farthest each got from there since, squared
  std::vector<Rational> radii_;
  std::vector<bool> spinning_;
  std::vector<Vec2> last_tested_;  // positions at the previous closure test
  int last_test_step_ = 0;
  std::map<double, StandoffCurve> curves_;  // by robot radius
  double separation_ = 0;
  double sensor_range_ = 0;
  Vec2 displacement_;
  Vec2 formation_centre_;      // transport: the formation's virtual centre
  std::vector<Vec2> offsets_;  // transport: each robot's place relative to it
  SimPhase phase_ = SimPhase::Approach;
  int step_ = 0;  // steps advanced so far
};

}  // namespace

const char* phase_name(SimPhase phase) {
  switch (phase) {
    case SimPhase::Approach:
      return "approach";
    case SimPhase::Search:
      return "search";
    case SimPhase::Closed:
      return "closed";
    case SimPhase::Transport:
      return "transport";
    case SimPhase::Arrived:
      return "arrived";
  }
  return "approach";
}

std::optional<SimPhase> phase_from_name(std::string_view name) {
  for (SimPhase p : {SimPhase::Approach, SimPhase::Search, SimPhase::Closed, SimPhase::Transport,
                     SimPhase::Arrived}) {
    if (name == phase_name(p)) return p;
  }
  return std::nullopt;
}

const char* closure_test_name(ClosureTest test) {
  return test == ClosureTest::Exact ? "exact" : "decentral";
}

Trajectory simulate(const Scene& start, const SimOptions& options,
                    const std::function<void(int)>& progress) {
  return Simulation(start, options).run(progress);
}

}  // namespace cagecheck
