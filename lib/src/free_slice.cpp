// One slice (DESIGN.md section 3): the free set of the reference point at a fixed exact
// orientation, bounded from outside (inscribed disc polygons) and inside (circumscribed).
#include <cagecheck/slice.hpp>

#include "cobstacle.hpp"
#include "penetration.hpp"

#include <chrono>
#include <map>

namespace cagecheck {
namespace {

using namespace detail;

Knowledge known(bool yes, bool no) { return yes ? Knowledge::Yes : (no ? Knowledge::No : Knowledge::Unknown); }

// Everything about the slice that does not depend on the disc polygons.
struct SliceGeometry {
  const Scene& scene;
  std::vector<ConvexPiece> reflected_body;
  std::vector<BoundarySegment> obstacle_segments;
  KPoint start;
  std::optional<FT> threshold_squared;
  bool start_free_exactly = false;
};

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

SliceBound compute_bound(const SliceGeometry& g, DiscBound disc, int disc_vertices) {
  std::vector<BoundarySegment> segments = g.obstacle_segments;
  // One shape per radius, translated to each centre (DESIGN.md section 3).
  std::map<Rational, std::vector<BoundarySegment>> shape_of_radius;
  for (const Robot& robot : g.scene.robots) {
    auto it = shape_of_radius.find(robot.radius);
    if (it == shape_of_radius.end()) {
      it = shape_of_radius
               .emplace(robot.radius, robot_shape_boundary(
                                          g.reflected_body,
                                          disc_polygon(robot.radius, disc_vertices, disc)))
               .first;
    }
    const auto moved = translated(it->second, to_kernel(robot.center) - CGAL::ORIGIN);
    segments.insert(segments.end(), moved.begin(), moved.end());
  }
  const CoverArrangement arrangement(segments);
  SliceBound bound;
  bound.disc = disc;
  bound.disc_vertices = disc_vertices;
  // The inner bound's start is free only if the arrangement says so: an exactly touching start
  // is covered by a circumscribed polygon, and the inner set must stay inside the exact one.
  bound.component = start_component(arrangement, g.start,
                                    disc == DiscBound::Inscribed && g.start_free_exactly,
                                    g.threshold_squared);
  bound.arrangement_vertices = arrangement.vertices();
  bound.arrangement_edges = arrangement.edges();
  bound.arrangement_faces = arrangement.faces();
  bound.free_components = arrangement.component_count();
  return bound;
}

}  // namespace

SliceReport compute_slice(const Scene& scene, const ExactRotation& rotation,
                          const SliceOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  SliceReport report;
  report.rotation = rotation;
  report.requested_radians = rotation.angle_estimate();
  report.angle_error = angle_error_bound(rotation, report.requested_radians);
  report.reference = scene.reference;
  report.threshold = scene.threshold;

  // Body frame: the reference point at the origin.
  PolygonWithHoles body = scene.object;
  auto shift = [&](Ring& ring) {
    for (Point2& p : ring) p = Point2{p.x - scene.reference.x, p.y - scene.reference.y};
  };
  shift(body.outer);
  for (Ring& hole : body.holes) shift(hole);
  const std::vector<Ring> body_triangles = triangulate(body);
  std::vector<std::vector<Ring>> obstacle_triangles;
  for (const Obstacle& o : scene.obstacles) obstacle_triangles.push_back(triangulate({o.vertices, {}}));

  report.penetrations =
      penetrations_at(scene, body_triangles, obstacle_triangles, rotation, scene.reference);

  SliceGeometry g{scene, reflected_rotated(body_triangles, rotation), {}, to_kernel(scene.reference),
                  std::nullopt, !report.penetrating()};
  if (scene.threshold) g.threshold_squared = to_ft(*scene.threshold * *scene.threshold);
  for (const auto& triangles : obstacle_triangles) {
    const auto boundary = obstacle_shape_boundary(triangles, g.reflected_body);
    g.obstacle_segments.insert(g.obstacle_segments.end(), boundary.begin(), boundary.end());
  }

  for (int m = std::max(4, options.disc_vertices);; m *= 2) {
    report.outer = compute_bound(g, DiscBound::Inscribed, m);
    report.inner = compute_bound(g, DiscBound::Circumscribed, m);
    const FreeComponent& out = report.outer.component;
    const FreeComponent& in = report.inner.component;
    // inner component (inside the exact one) unbounded => exact unbounded; outer component
    // (containing the exact one) bounded => exact bounded. Same for reaching the threshold.
    report.bounded = known(out.start_free && out.bounded, in.start_free && !in.bounded);
    report.reaches_threshold = known(in.start_free && in.reaches_threshold,
                                     out.start_free && !out.reaches_threshold);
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

SliceReport compute_slice_near(const Scene& scene, double radians, double tolerance,
                               const SliceOptions& options) {
  const ExactRotation rotation = radians == 0.0 ? identity_rotation() : rotation_near(radians, tolerance);
  SliceReport report = compute_slice(scene, rotation, options);
  report.requested_radians = radians;
  report.angle_error = angle_error_bound(rotation, radians);
  return report;
}

}  // namespace cagecheck
