#include "closure/escape_shortcuts.hpp"

#include "closure/escape_path.hpp"
#include "closure/planned_witness.hpp"
#include "closure/straight_slide.hpp"

#include <cmath>

namespace cagecheck::detail {
namespace {

// The planner's margin, in units of the object's radius: what the bench's RRT-Connect keeps
// (rho / 200), enough for witness steps that the validator accepts without contact turns.
constexpr double kPlannerMargin = 1.0 / 200;
// A witness longer than this many poses costs more to validate than the arcs it would save, and
// its validation (which does not look at the deadline) stays within about half a second.
constexpr std::size_t kMaxPlannedPoses = 5000;

// Where a pose ends an escape, as the validator decides it: beyond the threshold, or without one
// beyond every robot and obstacle and the object's radius (M + rho).
double goal_radius(const FloatModel& m, const std::optional<FT>& threshold_squared) {
  if (threshold_squared) return std::sqrt(CGAL::to_double(*threshold_squared));
  double clutter = 0;
  for (std::size_t i = 0; i < m.centres.size(); ++i)
    clutter = std::max(clutter, norm(m.centres[i]) + m.radii[i]);
  for (const auto& o : m.obstacles) {
    for (const Vec& v : o) clutter = std::max(clutter, norm(v));
  }
  return clutter + m.rho;
}

}  // namespace

EscapeShortcuts::EscapeShortcuts(const Scene& scene, const SliceBuilder& builder,
                                 LazyWitnessValidator& validator, const Deadline& deadline,
                                 const Rational& reach, const std::optional<FT>& threshold_squared,
                                 bool straight_slides, bool sampled_escapes)
    : scene_(scene),
      builder_(builder),
      validator_(validator),
      deadline_(deadline),
      reach_(reach),
      threshold_squared_(threshold_squared),
      straight_slides_(straight_slides),
      sampled_escapes_(sampled_escapes),
      start_(to_kernel(scene.reference)) {}

std::optional<EscapeWitness> EscapeShortcuts::straight_slide() {
  if (!straight_slides_) return std::nullopt;
  EscapeWitness start;
  start.poses.push_back(WitnessPose{scene_.reference, identity_rotation(), 0.0});
  return slid_out(start);
}

// `prefix` (ending at the start position, at some exact rotation) followed by one straight
// slide at that rotation to beyond the escape reach, if a planned direction validates.
std::optional<EscapeWitness> EscapeShortcuts::slid_out(const EscapeWitness& prefix) {
  constexpr int kSlidePlans = 4;
  const WitnessPose& last = prefix.poses.back();
  for (const SlidePlan& plan :
       plan_slides(scene_, last.rotation.angle_estimate(), to_double(reach_), kSlidePlans)) {
    deadline_.check();
    // Scaled by the larger coordinate, the exact direction is at least 1 long: the end is at
    // least `reach` from the start.
    const Rational ux(plan.x), uy(plan.y);
    const Rational scale = std::max(abs(ux), abs(uy));
    const Point2 end{scene_.reference.x + reach_ * ux / scale,
                     scene_.reference.y + reach_ * uy / scale};
    // The slide's own leg first (the cheap part; the turn before it is the same for every
    // direction), then the whole witness.
    if (!validator_.get().translation_clear(last.rotation, last.position, end)) continue;
    EscapeWitness w = prefix;
    w.poses.push_back(WitnessPose{end, last.rotation, last.theta});
    w.splits.push_back(std::nan(""));
    if (validator_.get().check(w).valid) return w;
  }
  return std::nullopt;
}

// One slice per plan instead of every arc refined until the inner graph connects; a plan that
// fails costs only its slice.
std::optional<EscapeWitness> EscapeShortcuts::turn_then_slide(
    int disc_vertices, const std::function<bool()>& start_slice_decides) {
  const std::vector<TurnPlan> plans = plan_turns(scene_, 3, deadline_);
  // Straight slides after each turn first: no slice at all.
  if (straight_slides_) {
    for (const TurnPlan& plan : plans) {
      deadline_.check();
      if (auto slid = slid_out(turn_in_place(plan))) return slid;
    }
  }
  if (start_slice_decides()) return std::nullopt;
  for (const TurnPlan& plan : plans) {
    deadline_.check();
    if (auto w = out_through_slice(turn_in_place(plan), disc_vertices)) return w;
  }
  return std::nullopt;
}

// After the turn, out through the exact slice at the turned orientation, if the start lies in
// an escaping component there and the whole witness validates.
std::optional<EscapeWitness> EscapeShortcuts::out_through_slice(EscapeWitness w,
                                                                int disc_vertices) {
  const ExactRotation target = w.poses.back().rotation;
  const double previous = w.poses.back().theta;
  const CoverArrangement arrangement(
      builder_.segments(
          target, SliceModel{DiscBound::Circumscribed, Rational(0), disc_vertices, {}}, deadline_),
      deadline_);
  const auto component = arrangement.component_at(start_);
  if (!component) return std::nullopt;
  const ComponentSummary summary = arrangement.components(start_, false)[*component];
  if (!summary.unbounded && !(threshold_squared_ && summary.farthest_squared > *threshold_squared_))
    return std::nullopt;
  const FT far = far_distance(arrangement, reach_, start_);
  const KPoint goal = summary.unbounded ? KPoint(start_.x() + far, start_.y())
                                        : arrangement.farthest_vertex(*component, start_);
  const auto waypoints =
      path_in_component(arrangement, *component, start_, goal, start_, far + 2, deadline_);
  if (!waypoints) return std::nullopt;
  for (std::size_t i = 1; i < waypoints->size(); ++i) {
    w.poses.push_back(WitnessPose{to_point((*waypoints)[i]), target, previous});
    w.splits.push_back(std::nan(""));
  }
  w = shortened(w, validator_.get());
  if (validator_.get().check(w).valid) return w;
  return std::nullopt;
}

// The plan's turn in place at the start as witness legs between exact rotations.
EscapeWitness EscapeShortcuts::turn_in_place(const TurnPlan& plan) const {
  EscapeWitness w;
  w.poses.push_back(WitnessPose{scene_.reference, identity_rotation(), 0.0});
  double previous = 0;
  for (std::size_t k = 1; k < plan.angles.size(); ++k) {
    const ExactRotation r = rotation_near(plan.angles[k], 1e-6);
    const double label = label_near(r, plan.angles[k]);  // unwrapped to the planned turn
    w.splits.push_back(0.5 * (previous + label));
    w.poses.push_back(WitnessPose{scene_.reference, r, label});
    previous = label;
  }
  return w;
}

std::optional<EscapeWitness> EscapeShortcuts::sampled_escape(std::int64_t evaluations) {
  if (!sampled_escapes_) return std::nullopt;
  planner();
  // Each call halves the margin (down to a sixteenth of the first): the first calls look for
  // roomy escapes, whose witnesses are short; later ones may squeeze through narrow passages.
  const double margin =
      std::ldexp(kPlannerMargin * planner_->rho(), -std::min(planner_calls_++, 4));
  const auto path = planner_->grow(evaluations, deadline_, margin);
  if (!path) return std::nullopt;
  sampled_escapes_ = false;  // one path, one witness: a failed one is not tried again
  auto w = witness_from_plan(scene_, *planner_, *path, kMaxPlannedPoses, deadline_);
  if (!w) return std::nullopt;
  EscapeWitness shorter = shortened(*w, validator_.get());
  if (validator_.get().check(shorter).valid) return shorter;
  return std::nullopt;
}

std::optional<EscapeWitness> EscapeShortcuts::full_turn() {
  // Half turns, so that every planned motion is shorter than a turn (its steps interpolate the
  // angle between the ends).
  const std::vector<PlannedPose> turn{{0, 0, 0}, {0, 0, M_PI}, {0, 0, 2 * M_PI}};
  auto w = witness_from_plan(scene_, planner(), turn, kMaxPlannedPoses, deadline_);
  if (w && validator_.get().check_path(*w).valid) return w;
  return std::nullopt;
}

EscapePlanner& EscapeShortcuts::planner() {
  if (!planner_) {
    FloatModel model = float_model_of(scene_);
    const double radius = goal_radius(model, threshold_squared_);
    const double margin = kPlannerMargin * model.rho;
    planner_.emplace(std::move(model), radius, margin);
  }
  return *planner_;
}

}  // namespace cagecheck::detail
