// verify(): the checks common to both modes, then the mode itself (docs/theory.md, "What the
// answers mean").
#include <cagecheck/closure/verify.hpp>

#include "closure/certified_verifier.hpp"
#include "closure/energy_ceiling.hpp"
#include "closure/immobility.hpp"
#include "closure/proven_motions.hpp"
#include "closure/sampled_verifier.hpp"
#include "closure/scene_frame.hpp"
#include "closure/turn_out_of_contact.hpp"
#include "geometry/exact_bounds.hpp"
#include "scene/penetration.hpp"
#include "scene/supported_range.hpp"
#include "slice/slice_builder.hpp"
#include "witness/witness_end.hpp"

#include <algorithm>
#include <limits>

namespace cagecheck {

namespace {

// The threshold in the scene's frame. One at or beyond M + rho (M: the radius about the start
// holding every robot and obstacle, rho: the object's radius about its reference point) is
// infinity in all but name: beyond M + rho the object translates away freely (docs/theory.md,
// "Escape"), so reaching past such a threshold is escaping, and a cage never reaches that far.
// Dropping it keeps the verifiers' far points near the scene instead of at the threshold.
std::optional<Rational> effective_threshold(const Scene& local,
                                            const std::optional<Rational>& threshold,
                                            const detail::SceneFrame& frame) {
  if (!threshold) return std::nullopt;
  const Rational d = *threshold / frame.unit();
  Rational rho2 = 0;
  for (const Point2& p : local.object.outer) rho2 = std::max(rho2, Rational(p.x * p.x + p.y * p.y));
  Rational reach = 0;
  for (const Robot& r : local.robots) {
    reach = std::max(
        reach,
        Rational(detail::sqrt_upper(r.center.x * r.center.x + r.center.y * r.center.y) + r.radius));
  }
  for (const Obstacle& o : local.obstacles) {
    for (const Point2& p : o.vertices)
      reach = std::max(reach, detail::sqrt_upper(p.x * p.x + p.y * p.y));
  }
  reach += detail::sqrt_upper(rho2);
  if (d >= reach) return std::nullopt;
  return d;
}

// A witness made without a threshold that effective_threshold() dropped ends beyond M + rho,
// where the object translates straight away from the start freely (every point of it moves
// away from the start: docs/theory.md, "Escape"); a last translation leg of that kind takes it
// past the threshold. The validator checks it with the rest.
void reach_past(EscapeWitness& w, const Point2& start, const Rational& threshold) {
  const WitnessPose last = w.poses.back();
  const Point2 v{last.position.x - start.x, last.position.y - start.y};
  const Rational norm = std::max(abs(v.x), abs(v.y));  // |v| >= norm
  if (norm == 0 || v.x * v.x + v.y * v.y > threshold * threshold) return;
  const Rational k = threshold / norm + 1;  // |k v| >= k norm > threshold
  w.poses.push_back(
      WitnessPose{Point2{start.x + k * v.x, start.y + k * v.y}, last.rotation, last.theta});
  w.splits.push_back(std::numeric_limits<double>::quiet_NaN());
}

// A report made in the scene's frame, in world terms: lengths scaled back (rounded outwards),
// the witness moved back and validated again against the scene as given, by the independent
// validator (what is reported must hold for the file, not only for its image).
VerifyReport in_world(VerifyReport report, const Scene& scene,
                      const std::optional<Rational>& threshold, const detail::SceneFrame& frame) {
  report.reference = scene.reference;
  report.threshold = threshold;
  if (report.cage) {
    report.cage->max_displacement_lower = frame.length_down(report.cage->max_displacement_lower);
    report.cage->max_displacement_upper = frame.length_up(report.cage->max_displacement_upper);
    report.cage->window = frame.length_up(report.cage->window);
  }
  if (report.unresolved)
    report.unresolved->finest_epsilon = frame.length_up(report.unresolved->finest_epsilon);
  if (report.witness) {
    report.witness = frame.to_world(std::move(*report.witness));
    if (threshold) reach_past(*report.witness, scene.reference, *threshold);
    const WitnessValidator validator(scene, threshold);
    const WitnessCheck check = validator.check(*report.witness);
    if (!check.valid) {
      report.verdict = Verdict::Undecided;
      report.reason =
          "internal error: the escape witness failed validation in the scene's own coordinates (" +
          check.problem + "); please report this scene";
      report.witness.reset();
    } else {
      detail::end_at_first_escape(*report.witness, validator);
    }
  }
  return report;
}

// Each verdict carries its own part of the report (verdict.hpp): an undecided run stopped
// anywhere gets its (possibly empty) Unresolved; a cage without its bounds is a bug.
void carry_evidence(VerifyReport& report) {
  if (report.verdict != Verdict::Escapes) report.witness.reset();
  if (report.verdict == Verdict::Undecided && !report.unresolved) report.unresolved.emplace();
  if (report.verdict != Verdict::Undecided) report.unresolved.reset();
  const bool bounded = report.verdict == Verdict::Caged || report.verdict == Verdict::Immobilized ||
                       report.verdict == Verdict::ClosedAtSamples;
  if (bounded && !report.cage) throw std::logic_error("verify: a cage verdict without its bounds");
  if (!bounded) report.cage.reset();
}

// Undecided because the start touches and no translation leaves the contacts.
bool undecided_in_contact(const VerifyReport& r) {
  return r.verdict == Verdict::Undecided && r.unresolved && r.unresolved->start_in_contact;
}

// The certified run and, where it ends undecided in contact, a first turn out of the contacts
// (turn_out_of_contact.hpp). A run that only paused for the turn (VerifyOptions::
// contact_turn_arcs) tries it with each turned scene held to the pause's arcs (a turn verifies up
// to ten), and when that proves nothing goes on without the pause to the arc limit; if it ends
// in contact again, the turns are tried once more at the full limit, as when nothing paused.
VerifyReport certified_with_contact_turn(const Scene& local, const VerifyOptions& o,
                                         const std::optional<Rational>& threshold,
                                         std::chrono::steady_clock::time_point started) {
  VerifyReport report = detail::verify_certified(local, o, threshold, started);
  if (!undecided_in_contact(report)) return report;
  const bool paused =
      o.contact_turn_arcs > 0 && o.contact_turn_arcs < o.max_arcs &&
      report.reason.rfind(detail::contact_pause_reason(o.contact_turn_arcs), 0) == 0;
  if (paused) {
    VerifyOptions turning = o;
    turning.max_arcs = o.contact_turn_arcs;
    if (auto turned = detail::verify_after_turning(local, turning, threshold, started))
      return std::move(*turned);
    VerifyOptions rest = o;
    rest.contact_turn_arcs = 0;
    report = detail::verify_certified(local, rest, threshold, started);
    if (!undecided_in_contact(report)) return report;
  }
  if (auto turned = detail::verify_after_turning(local, o, threshold, started))
    return std::move(*turned);
  return report;
}

// What the object overlaps at its pose (exact).
std::vector<Penetration> penetrations_at_pose(const Scene& scene) {
  const detail::SliceBuilder builder(scene);
  return detail::penetrations_at(scene, builder.body_triangles(), builder.obstacle_triangles(),
                                 identity_rotation(), scene.reference);
}

}  // namespace

namespace detail {

ProvenMotions proven_motions(const Scene& scene, const VerifyOptions& options,
                             const MotionSearch& search) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<Rational> threshold = threshold_in_force(scene, options);
  if (const std::string problem = range_problem(scene); !problem.empty())
    return {std::nullopt, "outside the supported range: " + problem};
  if (const auto p = penetrations_at_pose(scene); !p.empty())
    return {std::nullopt, "the object overlaps " + p.front().element + " at its pose"};
  if (first_order_immobilized(scene)) {
    // No motion at all: the start's orientation and place only.
    CageBounds none;
    none.orientations_lower = CageBounds::ReachedOrientations{false, 0.0, 0.0, false};
    return {none, {}};
  }
  const SceneFrame frame(scene);
  const Scene local = frame.local(scene);
  MotionSearch s = search;
  s.window_half_width = search.window_half_width / to_double(frame.unit());
  std::optional<CageBounds> found = proven_motions_certified(
      local, options, effective_threshold(local, threshold, frame), started, s);
  if (!found)
    return {std::nullopt, stop_requested(options) ? "stopped" : "the time limit ended the search"};
  found->max_displacement_lower = frame.length_down(found->max_displacement_lower);
  return {found, {}};
}

}  // namespace detail

std::vector<ElementProblem> invalid_scene_elements(const Scene& scene) {
  if (const std::string problem = detail::range_problem(scene); !problem.empty()) {
    return {{"", "outside the supported range: " + problem}};
  }
  std::vector<ElementProblem> out;
  for (const Penetration& p : penetrations_at_pose(scene))
    out.push_back(
        {p.element, "overlaps the object at its pose (touching is allowed, overlap is not)"});
  return out;
}

std::vector<std::string> invalid_scene_problems(const Scene& scene) {
  std::vector<std::string> out;
  for (const ElementProblem& p : invalid_scene_elements(scene))
    out.push_back(p.element.empty() ? p.message : p.element + ": " + p.message);
  return out;
}

std::optional<Rational> threshold_in_force(const Scene& scene, const VerifyOptions& options) {
  return options.threshold ? options.threshold->distance : scene.threshold;
}

VerifyReport verify(const Scene& scene, const VerifyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::optional<Rational> threshold = threshold_in_force(scene, options);

  VerifyReport report;
  report.mode = options.mode;
  report.reference = scene.reference;
  report.threshold = threshold;
  // Scenes made in code have not been through the reader's range check.
  if (const std::string problem = detail::range_problem(scene); !problem.empty()) {
    report.verdict = Verdict::Invalid;
    report.reason = "outside the supported range: " + problem;
    report.scene_name = scene.name;
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return report;
  }
  report.penetrations = penetrations_at_pose(scene);
  if (!report.penetrations.empty()) {
    report.verdict = Verdict::Invalid;
    report.reason = "the object penetrates";
    for (const Penetration& p : report.penetrations) report.reason += " " + p.element;
    report.reason += " at its pose";
  } else if (detail::first_order_immobilized(scene)) {
    // The touching robots hold the object to first order: no motion at all, so no escape.
    report.verdict = Verdict::Immobilized;
    report.reason = "the touching robots immobilize the object to first order (form closure)";
    report.cage = CageBounds{};  // no orientation but the start's, no displacement
  } else {
    // The verifiers work in the scene's own frame (scene_frame.hpp): reference point at the
    // origin, lengths in units of the object's extent, so that no double they use depends on
    // where the scene lies or on its unit; the report is mapped back exactly.
    const detail::SceneFrame frame(scene);
    const Scene local = frame.local(scene);
    const std::optional<Rational> local_threshold = effective_threshold(local, threshold, frame);
    if (options.mode == VerifyMode::Certified) {
      VerifyOptions o = options;
      if (o.ceiling) {
        o.ceiling = detail::local_ceiling(frame, *o.ceiling);
        o.straight_slides = false;  // the slide plans do not know the ceiling
        o.sampled_escapes = false;  // nor does the sampling planner
      }
      report = certified_with_contact_turn(local, o, local_threshold, started);
    } else if (options.ceiling) {
      throw std::invalid_argument("verify: a ceiling needs certified mode");
    } else {
      try {
        report = detail::verify_sampled(local, options, local_threshold, started);
      } catch (const detail::TimeLimitReached&) {
        report.verdict = Verdict::Undecided;
        report.reason = stop_requested(options) ? "stopped" : "time limit reached";
      }
    }
    report = in_world(std::move(report), scene, threshold, frame);
  }
  carry_evidence(report);
  report.scene_name = scene.name;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace cagecheck
