#include "closure/turn_out_of_contact.hpp"

#include "closure/certified_verifier.hpp"

#include <cagecheck/witness/witness_validator.hpp>

#include <cmath>

namespace cagecheck::detail {
namespace {

ExactRotation compose(const ExactRotation& a, const ExactRotation& b) {  // a after b
  ExactRotation r;
  r.cos = a.cos * b.cos - a.sin * b.sin;
  r.sin = a.sin * b.cos + a.cos * b.sin;
  r.angle_lower = a.angle_lower + b.angle_lower;
  r.angle_upper = a.angle_upper + b.angle_upper;
  return r;
}

Point2 turned(const Point2& v, const Point2& about, const ExactRotation& r) {
  const Point2 t = r.apply(Point2{v.x - about.x, v.y - about.y});
  return Point2{about.x + t.x, about.y + t.y};
}

Scene turned_scene(const Scene& scene, const ExactRotation& r) {
  Scene out = scene;
  for (Point2& v : out.object.outer) v = turned(v, scene.reference, r);
  for (Ring& hole : out.object.holes) {
    for (Point2& v : hole) v = turned(v, scene.reference, r);
  }
  return out;
}

}  // namespace

std::optional<VerifyReport> verify_after_turning(const Scene& scene, const VerifyOptions& options,
                                                 const std::optional<Rational>& threshold,
                                                 std::chrono::steady_clock::time_point started) {
  const WitnessValidator validator(scene, threshold);
  const auto out_of_time = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >=
           options.time_limit;
  };
  // Both ways, from a tenth of a radian down: the first turn the exact rule accepts.
  for (const double sign : {1.0, -1.0}) {
    for (const double size : {0.1, 0.03, 0.01, 0.003, 0.001}) {
      if (out_of_time()) return std::nullopt;
      const double phi = sign * size;
      const ExactRotation r = rotation_near(phi, 1e-9);
      EscapeWitness turn;
      turn.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
      turn.poses.push_back(WitnessPose{scene.reference, r, phi});
      turn.splits.push_back(0.5 * phi);
      if (!validator.check_path(turn).valid) continue;
      VerifyReport after = verify_certified(turned_scene(scene, r), options, threshold, started);
      if (after.verdict == Verdict::Escapes && after.witness) {
        EscapeWitness w = turn;
        const EscapeWitness& rest = *after.witness;
        for (std::size_t i = 1; i < rest.poses.size(); ++i) {
          const WitnessPose& p = rest.poses[i];
          w.poses.push_back(WitnessPose{p.position, compose(p.rotation, r), p.theta + phi});
          w.splits.push_back(std::isfinite(rest.splits[i - 1]) ? rest.splits[i - 1] + phi
                                                               : rest.splits[i - 1]);
        }
        if (!validator.check(w).valid) continue;
        after.witness = std::move(w);
        after.reason =
            "found after a first turn of " + std::to_string(phi) +
            " rad out of a contact (checked exactly: no translation leaves the contacts)" +
            (after.reason.empty() ? "" : "; " + after.reason);
        after.arc_spans.clear();  // the turned scene's arcs, not the scene's
        return after;
      }
      if (out_of_time()) return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace cagecheck::detail
