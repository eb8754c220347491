// The escape energy (docs/theory.md, "Escape energy"): the lower bound proven by certified
// verify with a ceiling on the centre of mass (bisection), the upper bound by validated escapes
// measured at their highest pose.
#include <cagecheck/quality/escape_energy.hpp>

#include <cagecheck/closure/incremental_verifier.hpp>

#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cagecheck {
namespace {

Rational dot(const Point2& a, const Point2& b) {
  return a.x * b.x + a.y * b.y;
}

// The witness's highest rise of up . p above its first pose, and the first pose that reaches it.
std::pair<Rational, std::size_t> highest_pose(const EscapeWitness& witness, const Point2& up) {
  if (witness.poses.empty()) return {Rational(0), 0};
  const Rational h0 = dot(up, witness.poses.front().position);
  std::pair<Rational, std::size_t> best{Rational(0), 0};
  for (std::size_t i = 0; i < witness.poses.size(); ++i) {
    const Rational rise = dot(up, witness.poses[i].position) - h0;
    if (rise > best.first) best = {rise, i};
  }
  return best;
}

// The witness with every pose above `level` (along `up`) lowered straight down to it: the same
// turns and slides, never higher. Rotation legs stay in place (equal positions stay equal).
EscapeWitness held_down(EscapeWitness w, const Point2& up, const Rational& level) {
  const Rational up2 = dot(up, up);
  for (WitnessPose& pose : w.poses) {
    const Rational over = dot(up, pose.position) - level;
    if (over > 0) {
      pose.position =
          Point2{pose.position.x - over * up.x / up2, pose.position.y - over * up.y / up2};
    }
  }
  return w;
}

// Bisection steps for holding an escape down (validator calls, a few milliseconds each).
constexpr int kHoldDownSteps = 12;

class EnergySearch {
 public:
  EnergySearch(const Scene& scene, const EnergyOptions& options)
      : scene_(centered_on_mass(scene)),
        threshold_moved_(scene.threshold && scene.reference != scene_.reference),
        options_(options),
        up_{-options.gravity.x, -options.gravity.y},
        start_height_(dot(up_, scene_.reference)),
        verifier_(options.verify),
        started_(std::chrono::steady_clock::now()) {
    const Rational g2 = dot(up_, up_);
    report_.gravity_upper = detail::sqrt_upper(g2);
    report_.gravity_lower = detail::sqrt_lower(g2);
    report_.center_of_mass = scene_.reference;
  }

  EnergyReport run() {
    VerifyReport start = check(scene_, std::nullopt);
    report_.verdict = start.verdict;
    if (proves_closure(start.verdict)) {
      report_.infinite = true;
      report_.note = "the object is caged: no escape at any energy";
      return finish();
    }
    if (start.verdict != Verdict::Escapes || !start.witness) {
      report_.note = "the scene itself is not decided (" +
                     std::string(verdict_name(start.verdict)) + "): no bracket";
      return finish();
    }
    report_.lower = Rational(0);
    take_upper(std::move(*start.witness));
    if (*report_.upper > 0) level_slide();
    if (*report_.upper > 0) hold_down();
    if (*report_.upper > 0) bisect();
    report_.zero = *report_.upper == 0;
    return finish();
  }

 private:
  VerifyReport check(const Scene& s, const std::optional<Rational>& rise) {
    ++report_.verifies;
    VerifyOptions o = options_.verify;
    if (rise) o.ceiling = Ceiling{up_, start_height_ + *rise};
    return verifier_.verify(s, o);
  }

  // The budget spent, or the call stopped (VerifyOptions::stop: every verify would end at once).
  bool out_of_time() const {
    if (stop_requested(options_.verify)) return true;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
           options_.time_budget;
  }

  EnergyReport finish() {
    report_.verifies_from_earlier_arcs = verifier_.started_from_earlier_arcs();
    report_.verifies_from_earlier_escapes = verifier_.earlier_escapes_reused();
    if (threshold_moved_) {
      // The verdicts of `energy` and `verify` may differ on the same file: say why.
      report_.note += std::string(report_.note.empty() ? "" : "; ") +
                      "the threshold is measured at the center of mass here, not at the file's "
                      "reference point as verify measures it, so the two may disagree";
    }
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    return report_;
  }

  // Keeps `w` when it rises less than the best escape so far; says whether it did.
  bool take_upper(EscapeWitness w) {
    const auto [rise, pose] = highest_pose(w, up_);
    if (report_.upper && rise >= *report_.upper) return false;
    report_.upper = rise;
    report_.peak = pose;
    report_.witness = std::move(w);
    return true;
  }

  // A slide level with the start, perpendicular to gravity, either way, far past everything:
  // an escape that never rises (E* = 0) when the validator accepts it.
  void level_slide() {
    const WitnessValidator validator(scene_, scene_.threshold);
    Rational far = 1;
    const Point2& p0 = scene_.reference;
    const auto grow = [&](const Point2& p, const Rational& r) {
      far = std::max(far, Rational(abs(p.x - p0.x) + abs(p.y - p0.y) + r));
    };
    for (const Robot& r : scene_.robots) grow(r.center, r.radius);
    for (const Obstacle& o : scene_.obstacles) {
      for (const Point2& p : o.vertices) grow(p, Rational(0));
    }
    for (const Point2& p : scene_.object.outer) grow(p, Rational(0));
    if (scene_.threshold) far += *scene_.threshold;
    far *= 4;
    const Point2 side{-up_.y, up_.x};
    const Rational k = far / (abs(side.x) + abs(side.y));  // |k side| >= far / sqrt 2 * 2
    for (const int sign : {1, -1}) {
      EscapeWitness w;
      w.poses.push_back(WitnessPose{p0, identity_rotation(), 0.0});
      w.poses.push_back(WitnessPose{Point2{p0.x + sign * k * side.x, p0.y + sign * k * side.y},
                                    identity_rotation(), 0.0});
      w.splits.push_back(std::numeric_limits<double>::quiet_NaN());
      if (validator.check(w).valid) {
        take_upper(std::move(w));
        report_.note = "the object slides out level with its start: it escapes without rising";
        return;
      }
    }
  }

  // The best escape, held down to lower levels (validator calls only, no verify): escapes that
  // verify finds rise to whatever ceiling they were given wherever the way has room, and held
  // down they often stay valid well below it, so the upper bound drops to near the one rise the
  // way needs. First to the start's height while the lower bound is 0 (accepted, it proves
  // E* = 0 exactly); then bisected between the lower bound and the best escape's rise (a lower
  // bound above 0 is proven: every escape rises more, so holding down to it would fail).
  void hold_down() {
    const WitnessValidator validator(scene_, scene_.threshold);
    const auto held_to = [&](const Rational& level) {
      EscapeWitness w = held_down(*report_.witness, up_, start_height_ + level);
      if (!validator.check(w).valid) return false;
      take_upper(std::move(w));
      return true;
    };
    if (*report_.lower == 0 && held_to(Rational(0))) {
      report_.note =
          "the escape found, held down to the height it starts at, is still valid: it "
          "escapes without rising";
      return;
    }
    Rational below = *report_.lower;
    for (int step = 0; step < kHoldDownSteps && !narrow_to(below, options_.tolerance / 4); ++step) {
      const Rational level = (below + *report_.upper) / 2;
      if (!held_to(level)) below = level;
    }
  }

  // The upper bound is within `tolerance` of `level`, relative to it.
  bool narrow_to(const Rational& level, double tolerance) const {
    return *report_.upper <= 0 || to_double((*report_.upper - level) / *report_.upper) <= tolerance;
  }

  bool narrow() const { return narrow_to(*report_.lower, options_.tolerance); }

  // Between the proven lower bound and `probe` (at most the best escape's rise): a cage under
  // the ceiling raises the lower bound, an escape under it may lower the upper bound, anything
  // else only moves the probe down.
  void bisect() {
    Rational probe = *report_.upper;
    for (int step = 0; step < options_.steps && !narrow(); ++step) {
      if (out_of_time()) {
        report_.note =
            "the time budget ended the bisection after " + std::to_string(step) + " steps";
        return;
      }
      const Rational mid = (*report_.lower + probe) / 2;
      VerifyReport r = check(scene_, mid);
      if (proves_closure(r.verdict)) {
        report_.lower = mid;
      } else {
        if (r.verdict == Verdict::Escapes && r.witness) {
          if (take_upper(std::move(*r.witness))) hold_down();
        }
        probe = std::min(mid, *report_.upper);
      }
      if (probe <= *report_.lower) break;
    }
  }

  Scene scene_;
  bool threshold_moved_;  // a finite threshold, measured at the centre of mass, not the reference
  EnergyOptions options_;
  Point2 up_;
  Rational start_height_;
  // The probes differ in their ceiling only: each starts from the last cage's arcs.
  IncrementalVerifier verifier_;
  std::chrono::steady_clock::time_point started_;
  EnergyReport report_;
};

}  // namespace

Scene centered_on_mass(const Scene& scene) {
  Scene out = scene;
  out.reference = scene.center_of_mass ? *scene.center_of_mass : geom::area_centroid(scene.object);
  out.reference_given = true;
  out.center_of_mass.reset();
  return out;
}

Rational witness_rise(const EscapeWitness& witness, const Point2& up) {
  return highest_pose(witness, up).first;
}

EnergyReport escape_energy(const Scene& scene, const EnergyOptions& options) {
  if (options.gravity.x == 0 && options.gravity.y == 0)
    throw std::invalid_argument("energy: gravity must not be zero");
  return EnergySearch(scene, options).run();
}

}  // namespace cagecheck
