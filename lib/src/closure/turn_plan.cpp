#include "closure/turn_plan.hpp"

#include "closure/float_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cagecheck::detail {
namespace {

// A chord between angularly neighbouring robots: its direction and how much of it the two discs
// leave free.
struct Chord {
  Vec direction;  // unit
  double free_length;
};

std::vector<Chord> neighbour_chords(const FloatModel& m, const std::vector<std::size_t>& order) {
  std::vector<Chord> chords;
  const std::size_t n = order.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k], j = order[(k + 1) % n];
    const Vec d = m.centres[j] - m.centres[i];
    const double len = std::hypot(d.x, d.y);
    if (len == 0) continue;
    chords.push_back(Chord{Vec{d.x / len, d.y / len}, len - m.radii[i] - m.radii[j]});
  }
  return chords;
}

// The object's extent along the unit direction u, in its own frame.
double extent(const std::vector<Vec>& ring, Vec u) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const Vec& v : ring) {
    lo = std::min(lo, dot(u, v));
    hi = std::max(hi, dot(u, v));
  }
  return hi - lo;
}

// A chord's direction turned by -angle (c, s its cosine and sine): the object's frame when the
// object is turned by angle.
Vec in_object_frame(Vec direction, double c, double s) {
  return Vec{c * direction.x + s * direction.y, -s * direction.x + c * direction.y};
}

// How much wider than the object, along their chord, the widest gap between angularly
// neighbouring robots is at `angle` (positive: the object may pass between them). The chord is
// turned by -angle into the object's frame instead of turning the object (one sine and cosine
// per angle: they dominated the profile when taken per chord).
double best_gap(const FloatModel& m, double angle, const std::vector<Chord>& chords) {
  const double c = std::cos(angle), s = std::sin(angle);
  double best = -HUGE_VAL;
  for (const Chord& chord : chords)
    best = std::max(best,
                    chord.free_length - extent(m.rings[0], in_object_frame(chord.direction, c, s)));
  return best;
}

struct Candidate {
  double gap;
  int direction;  // 0: turning by positive angles, 1: negative
  double angle;
};

// The orientations at which the object is narrowest along a chord. A convex body's width is
// least with an edge normal to the direction measured, so each edge of the outer ring turned
// normal to each chord (and half a turn on) gives one, for the chords wider than the narrowest
// width over those normals. Sampling every 0.1 degree misses passages narrower than that: a
// hexagon in a ring whose gaps are 1.0001 times its width fits through within 0.01 degree of
// its flats. `reach`: how far the turn in place gets each way.
void add_aligned_candidates(const FloatModel& m, const std::vector<Chord>& chords,
                            const std::array<double, 2>& reach, std::vector<Candidate>& out) {
  const std::vector<Vec>& ring = m.rings[0];
  std::vector<double> normals;
  double narrowest = HUGE_VAL;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec e = ring[(k + 1) % ring.size()] - ring[k];
    const double len = std::hypot(e.x, e.y);
    if (!(len > 0)) continue;
    normals.push_back(std::atan2(-e.x, e.y));
    narrowest = std::min(narrowest, extent(ring, Vec{e.y / len, -e.x / len}));
  }
  for (const Chord& chord : chords) {
    if (!(chord.free_length > narrowest)) continue;
    const double along = std::atan2(chord.direction.y, chord.direction.x);
    for (double normal : normals) {
      for (double half : {0.0, M_PI}) {
        const double angle = std::remainder(along - normal + half, 2 * M_PI);
        const double gap =
            chord.free_length -
            extent(ring, in_object_frame(chord.direction, std::cos(angle), std::sin(angle)));
        if (!(gap > 0)) continue;
        // Reached turning the shorter way if the turn gets there, else the longer way.
        const int way = angle >= 0 ? 0 : 1;
        if (std::abs(angle) <= reach[way]) {
          out.push_back(Candidate{gap, way, angle});
        } else if (2 * M_PI - std::abs(angle) <= reach[1 - way]) {
          out.push_back(Candidate{gap, 1 - way, angle >= 0 ? angle - 2 * M_PI : angle + 2 * M_PI});
        }
      }
    }
  }
}

}  // namespace

std::vector<TurnPlan> plan_turns(const Scene& scene, int max_plans, const Deadline& deadline) {
  const FloatModel m = float_model_of(scene);
  if (m.centres.size() < 2 || m.rho <= 0) return {};
  std::vector<std::size_t> order(m.centres.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::atan2(m.centres[a].y, m.centres[a].x) < std::atan2(m.centres[b].y, m.centres[b].x);
  });
  const std::vector<Chord> chords = neighbour_chords(m, order);
  // Turn each way until the clearance runs out (or a full turn), with steps the validator's turn
  // test accepts: it needs clearance >= rho * (half the step) at both ends; plan for 0.8 of that.
  constexpr double kDegree = M_PI / 180;
  constexpr double kSample = 0.1 * kDegree;  // fine enough for passages narrower than a degree
  std::vector<Candidate> candidates;
  std::array<std::vector<double>, 2> turns;  // angles reached, each way
  for (int way = 0; way < 2; ++way) {
    const double sign = way == 0 ? 1 : -1;
    std::vector<double>& path = turns[static_cast<std::size_t>(way)];
    path.push_back(0);
    double angle = 0, here = m.clearance(0);
    double next_sample = kSample;
    // At most kMaxSteps turn legs each way: a tight turn needs many tiny steps, each costing a
    // clearance evaluation here and a leg for the validator; such a scene is left to the arcs.
    constexpr std::size_t kMaxSteps = 2000;
    while (angle < M_PI + kDegree && here > 0 && path.size() <= kMaxSteps) {
      // A clearance costs robots x object vertices, far more than a look at the clock.
      deadline.check();
      double step = std::min(0.05, 1.6 * here / m.rho);
      double there = m.clearance(sign * (angle + step));
      for (int tries = 0; tries < 4 && 1.6 * there / m.rho < step; ++tries) {
        step = std::min(step, 1.6 * std::max(there, 0.0) / m.rho);
        there = m.clearance(sign * (angle + step));
      }
      if (step < 1e-5 || 1.6 * there / m.rho < step) break;
      angle += step;
      here = there;
      path.push_back(sign * angle);
      while (next_sample <= angle) {
        deadline.check();
        const double gap = best_gap(m, sign * next_sample, chords);
        if (gap > 0) candidates.push_back(Candidate{gap, way, sign * next_sample});
        next_sample += kSample;
      }
    }
  }
  std::vector<Candidate> aligned;
  add_aligned_candidates(m, chords, {std::abs(turns[0].back()), std::abs(turns[1].back())},
                         aligned);
  // The sampled orientations first, then the aligned ones, each by the widest gap first, at
  // least 5 degrees from every orientation chosen, at most `max_plans` of each. The aligned
  // ones come second: where a sample fits too, its escape is the one found before they existed
  // (the energy search starts from that escape's highest pose: on the regression ring
  // `ring-seed1-39` the aligned escape first found rose higher, 0.483 against 0.461).
  std::vector<TurnPlan> plans;
  std::vector<double> chosen;
  for (std::vector<Candidate>* list : {&candidates, &aligned}) {
    std::sort(list->begin(), list->end(),
              [](const Candidate& a, const Candidate& b) { return a.gap > b.gap; });
    int taken = 0;
    for (const Candidate& c : *list) {
      if (taken >= max_plans) break;
      if (std::any_of(chosen.begin(), chosen.end(),
                      [&](double a) { return std::abs(a - c.angle) < 5 * kDegree; }))
        continue;
      chosen.push_back(c.angle);
      ++taken;
      TurnPlan plan;
      for (double a : turns[static_cast<std::size_t>(c.direction)]) {
        if (std::abs(a) >= std::abs(c.angle)) break;
        plan.angles.push_back(a);
      }
      plan.angles.push_back(c.angle);
      plans.push_back(std::move(plan));
    }
  }
  return plans;
}

}  // namespace cagecheck::detail
