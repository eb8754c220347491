// verify(): the checks common to both modes, then the mode itself (DESIGN.md section 1).
#include <cagecheck/verify.hpp>

#include "certified_verifier.hpp"
#include "immobility.hpp"
#include "penetration.hpp"
#include "sampled_verifier.hpp"
#include "slice_builder.hpp"

namespace cagecheck {

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::Caged: return "caged";
    case Verdict::Escapes: return "escapes";
    case Verdict::Invalid: return "invalid";
    case Verdict::Undecided: return "undecided";
    case Verdict::Immobilized: return "immobilized";
  }
  return "undecided";
}

int verdict_exit_code(Verdict verdict) {
  switch (verdict) {
    case Verdict::Caged: return 0;
    case Verdict::Escapes: return 1;
    case Verdict::Invalid: return 2;
    case Verdict::Undecided: return 3;
    case Verdict::Immobilized: return 4;
  }
  return 3;
}

VerifyReport verify(const Scene& scene, const VerifyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<Rational> threshold = scene.threshold;
  if (options.threshold) threshold = options.threshold;
  if (options.threshold_infinite) threshold.reset();

  VerifyReport report;
  report.mode = options.mode;
  report.reference = scene.reference;
  report.threshold = threshold;
  {
    const detail::SliceBuilder builder(scene);
    report.penetrations = detail::penetrations_at(scene, builder.body_triangles(), builder.obstacle_triangles(),
                                                  identity_rotation(), scene.reference);
  }
  if (!report.penetrations.empty()) {
    report.verdict = Verdict::Invalid;
    report.reason = "the object penetrates";
    for (const Penetration& p : report.penetrations) report.reason += " " + p.element;
    report.reason += " at its pose";
  } else if (detail::first_order_immobilized(scene)) {
    // The touching robots hold the object to first order: no motion at all, so no escape.
    report.verdict = Verdict::Immobilized;
    report.reason = "the touching robots immobilize the object to first order (form closure)";
  } else if (options.mode == VerifyMode::Certified) {
    report = detail::verify_certified(scene, options, threshold, started);
  } else {
    try {
      report = detail::verify_sampled(scene, options, threshold, started);
    } catch (const detail::TimeLimitReached&) {
      report.verdict = Verdict::Undecided;
      report.reason = "time limit reached";
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace cagecheck
