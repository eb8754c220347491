// One slice (docs/theory.md, "Configuration space and slices"): the free set of the reference point
// at a fixed exact orientation, bounded from outside (inscribed disc polygons) and inside
// (circumscribed).
#include <cagecheck/slice/free_slice.hpp>

#include "scene/penetration.hpp"
#include "slice/free_slice_outer.hpp"
#include "slice/slice_builder.hpp"

#include <chrono>
#include <map>

namespace cagecheck {
namespace {

using namespace detail;

Knowledge known(bool yes, bool no) {
  return yes ? Knowledge::Yes : (no ? Knowledge::No : Knowledge::Unknown);
}

// The start's component in one bound. `start_free_exactly` lets an isolated free start (a vertex
// with no free edge) count as the component {start}; it is false for the inner bound, whose
// free set must stay inside the exact one on its own evidence.
FreeComponent start_component(const CoverArrangement& arrangement, const KPoint& start,
                              bool start_free_exactly, const std::optional<FT>& threshold_squared) {
  FreeComponent out;
  const auto id = arrangement.component_at(start);
  if (!id) {
    if (start_free_exactly) {
      out.start_free = true;
      out.bounded = true;
      out.isolated_point = true;
      out.area = Rational(0);
      out.farthest_squared = Rational(0);
    }
    return out;
  }
  out.start_free = true;
  const ComponentSummary c = arrangement.components(start)[*id];
  out.bounded = !c.unbounded;
  if (c.unbounded) {
    out.reaches_threshold = true;
    return out;
  }
  out.area = to_rational(c.area);
  out.farthest_squared = to_rational(c.farthest_squared);
  out.reaches_threshold = threshold_squared && c.farthest_squared > *threshold_squared;
  return out;
}

SliceBound compute_bound(const SliceBuilder& builder, const ExactRotation& rotation,
                         const KPoint& start, bool start_free_exactly,
                         const std::optional<FT>& threshold_squared, DiscBound disc,
                         int disc_vertices, std::optional<CoverArrangement>* keep) {
  CoverArrangement arrangement(builder.segments(rotation, SliceModel{disc, 0, disc_vertices, {}}));
  SliceBound bound;
  bound.disc = disc;
  bound.disc_vertices = disc_vertices;
  // The inner bound's start is free only if the arrangement says so: an exactly touching start
  // is covered by a circumscribed polygon, and the inner set must stay inside the exact one.
  bound.component = start_component(
      arrangement, start, disc == DiscBound::Inscribed && start_free_exactly, threshold_squared);
  bound.arrangement_vertices = arrangement.vertices();
  bound.arrangement_edges = arrangement.edges();
  bound.arrangement_faces = arrangement.faces();
  bound.free_components = arrangement.component_count();
  if (keep) keep->emplace(std::move(arrangement));
  return bound;
}

// The refinement loop of compute_slice; `keep_outer`, when given, receives the last outer
// arrangement.
SliceReport slice_report(const Scene& scene, const ExactRotation& rotation,
                         const SliceOptions& options, std::optional<CoverArrangement>* keep_outer) {
  const auto started = std::chrono::steady_clock::now();
  SliceReport report;
  report.rotation = rotation;
  report.requested_radians = rotation.angle_estimate();
  report.angle_error = angle_error_bound(rotation, report.requested_radians);
  report.reference = scene.reference;
  report.threshold = scene.threshold;

  const SliceBuilder builder(scene);
  report.penetrations = penetrations_at(scene, builder.body_triangles(),
                                        builder.obstacle_triangles(), rotation, scene.reference);
  const KPoint start = to_kernel(scene.reference);
  std::optional<FT> threshold_squared;
  if (scene.threshold) threshold_squared = to_ft(*scene.threshold * *scene.threshold);

  for (int m = std::max(4, options.disc_vertices);; m *= 2) {
    report.outer = compute_bound(builder, rotation, start, !report.penetrating(), threshold_squared,
                                 DiscBound::Inscribed, m, keep_outer);
    report.inner = compute_bound(builder, rotation, start, !report.penetrating(), threshold_squared,
                                 DiscBound::Circumscribed, m, nullptr);
    const FreeComponent& out = report.outer.component;
    const FreeComponent& in = report.inner.component;
    // inner component (inside the exact one) unbounded => exact unbounded; outer component
    // (containing the exact one) bounded => exact bounded. Same for reaching the threshold.
    report.bounded = known(out.start_free && out.bounded, in.start_free && !in.bounded);
    report.reaches_threshold =
        known(in.start_free && in.reaches_threshold, out.start_free && !out.reaches_threshold);
    const bool decided =
        report.bounded != Knowledge::Unknown && report.reaches_threshold != Knowledge::Unknown;
    if (report.penetrating() || decided || m * 2 > options.max_disc_vertices) break;
    ++report.refinements;
  }
  if (report.penetrating()) {
    report.bounded = Knowledge::Unknown;
    report.reaches_threshold = Knowledge::Unknown;
  }
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace

SliceReport compute_slice(const Scene& scene, const ExactRotation& rotation,
                          const SliceOptions& options) {
  return slice_report(scene, rotation, options, nullptr);
}

namespace detail {

SliceWithArrangement compute_slice_keeping_outer(const Scene& scene, const ExactRotation& rotation,
                                                 const SliceOptions& options) {
  std::optional<CoverArrangement> outer;
  SliceReport report = slice_report(scene, rotation, options, &outer);
  return SliceWithArrangement{std::move(report), std::move(*outer)};
}

}  // namespace detail

SliceReport compute_slice_near(const Scene& scene, double radians, double tolerance,
                               const SliceOptions& options) {
  const ExactRotation rotation =
      radians == 0.0 ? identity_rotation() : rotation_near(radians, tolerance);
  SliceReport report = compute_slice(scene, rotation, options);
  report.requested_radians = radians;
  report.angle_error = angle_error_bound(rotation, radians);
  return report;
}

}  // namespace cagecheck
