#include "closure/sampled_verifier.hpp"

#include "geometry/exact_bounds.hpp"
#include "slice/cover_arrangement.hpp"
#include "slice/deadline.hpp"
#include "slice/slice_builder.hpp"

#include <cagecheck/geometry/number_text.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace cagecheck::detail {
namespace {

// Sample slices use inscribed disc polygons: their components contain the exact ones, so a
// sample that this mode calls closed is closed exactly.
struct Sample {
  ExactRotation rotation;
  std::unique_ptr<CoverArrangement> arrangement;
  std::vector<BoundarySegment> boundary;
  std::vector<ComponentSummary> components;
};

class Sampler {
 public:
  Sampler(const Scene& scene, const VerifyOptions& options,
          const std::optional<Rational>& threshold, std::chrono::steady_clock::time_point started)
      : options_(options),
        started_(started),
        deadline_(started, options.time_limit, options.stop),
        builder_(scene),
        p0_(to_kernel(scene.reference)),
        count_(std::max(2, options.slices)),
        samples_(static_cast<std::size_t>(count_)) {
    if (threshold) threshold_squared_ = to_ft(*threshold * *threshold);
  }

  VerifyReport run(VerifyReport report) {
    report.arcs = static_cast<std::size_t>(count_);
    report.disc_vertices = kDiscVertices;
    report.reason = "sampled mode: slices every " + number_text(360.0 / count_) +
                    " degrees; it proves nothing between samples";
    const auto start = sample(0).arrangement->component_at(p0_);
    if (!start) {
      report.verdict = Verdict::Undecided;
      report.reason += "; the start is an isolated point of its slice";
      return report;
    }
    FT far = 0;
    bool escaped = false;
    int reached_forward = 0;
    int reached_backward = 0;
    for (int direction : {+1, -1}) {
      std::set<std::size_t> current{*start};
      int steps = 0;
      for (int k = 1; k <= count_ && !current.empty(); ++k) {
        for (std::size_t c : current) {
          const ComponentSummary& s = sample(index(direction * (k - 1))).components[c];
          if (s.unbounded || (threshold_squared_ && s.farthest_squared > *threshold_squared_))
            escaped = true;
          far = std::max(far, s.farthest_squared);
        }
        if (escaped) break;
        current = overlapping(index(direction * (k - 1)), index(direction * k), current);
        if (!current.empty()) steps = k;
      }
      (direction > 0 ? reached_forward : reached_backward) = steps;
      if (escaped || steps == count_) break;
    }
    if (escaped) {
      report.verdict = Verdict::OpenAtSamples;  // an overlap chain is not a motion: no proof
      return report;
    }
    report.verdict = Verdict::ClosedAtSamples;  // nothing is known between the samples
    const double step = 2 * M_PI / count_;
    CageBounds& seen = report.cage.emplace();  // what the samples saw, no bound on the motion
    seen.full_turn = reached_forward == count_ || reached_backward == count_;
    seen.orientation_max = seen.full_turn ? M_PI : reached_forward * step;
    seen.orientation_min = seen.full_turn ? -M_PI : -reached_backward * step;
    seen.max_displacement_upper = std::sqrt(to_double(to_rational(far)));
    seen.max_displacement_lower = seen.max_displacement_upper;
    return report;
  }

 private:
  static constexpr int kDiscVertices = 64;
  VerifyOptions options_;
  std::chrono::steady_clock::time_point started_;
  Deadline deadline_;
  SliceBuilder builder_;
  KPoint p0_;
  std::optional<FT> threshold_squared_;
  int count_;
  std::vector<Sample> samples_;

  std::size_t index(int k) const {
    return static_cast<std::size_t>(((k % count_) + count_) % count_);
  }

  const Sample& sample(std::size_t k) {
    Sample& s = samples_[k];
    if (!s.arrangement) {
      deadline_.check();
      s.rotation = k == 0 ? identity_rotation()
                          : rotation_near(2 * M_PI * static_cast<double>(k) / count_, 1e-9);
      s.arrangement = std::make_unique<CoverArrangement>(
          builder_.segments(s.rotation, SliceModel{DiscBound::Inscribed, 0, kDiscVertices, {}},
                            deadline_),
          deadline_);
      s.boundary = s.arrangement->union_boundary();
      s.components = s.arrangement->components(p0_, false);
    }
    return s;
  }

  // Components of slice b that overlap one of `from` (components of slice a).
  std::set<std::size_t> overlapping(std::size_t a, std::size_t b,
                                    const std::set<std::size_t>& from) {
    const Sample& sa = sample(a);
    const Sample& sb = sample(b);
    const CoverArrangement both(sa.boundary, sb.boundary, deadline_);
    std::set<std::size_t> out;
    for (const SharedPoint& sp : both.shared_points()) {
      const auto ca = sa.arrangement->component_at(sp.point);
      if (!ca || !from.count(*ca)) continue;
      if (const auto cb = sb.arrangement->component_at(sp.point)) out.insert(*cb);
    }
    return out;
  }
};

}  // namespace

VerifyReport verify_sampled(const Scene& scene, const VerifyOptions& options,
                            const std::optional<Rational>& threshold,
                            std::chrono::steady_clock::time_point started) {
  VerifyReport report;
  report.mode = VerifyMode::Sampled;
  report.reference = scene.reference;
  report.threshold = threshold;
  return Sampler(scene, options, threshold, started).run(std::move(report));
}

}  // namespace cagecheck::detail
