#include "closure/witness_building.hpp"

#include "closure/escape_path.hpp"
#include "closure/object_symmetry.hpp"
#include "geometry/exact_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cagecheck::detail {

Rational escape_reach(const Scene& scene, const Rational& rho,
                      const std::optional<Rational>& threshold) {
  Rational reach = rho + 1;
  for (const Robot& r : scene.robots) {
    const Rational dx = r.center.x - scene.reference.x, dy = r.center.y - scene.reference.y;
    reach = std::max(reach, Rational(sqrt_upper(dx * dx + dy * dy) + r.radius + rho + 1));
  }
  for (const Obstacle& o : scene.obstacles) {
    for (const Point2& p : o.vertices) {
      const Rational dx = p.x - scene.reference.x, dy = p.y - scene.reference.y;
      reach = std::max(reach, Rational(sqrt_upper(dx * dx + dy * dy) + rho + 1));
    }
  }
  if (threshold) reach = std::max(reach, Rational(*threshold + 1));
  return reach;
}

FT far_distance(const CoverArrangement& arrangement, const Rational& reach, const KPoint& start) {
  FT out = to_ft(reach);
  for (const KPoint& v : arrangement.vertex_points()) {
    out = std::max({out, CGAL::abs(v.x() - start.x()) + 1, CGAL::abs(v.y() - start.y()) + 1});
  }
  return out;
}

EscapeWitness shortened(const EscapeWitness& w, const WitnessValidator& validator) {
  EscapeWitness out;
  out.poses.push_back(w.poses.front());
  std::size_t i = 0;
  while (i + 1 < w.poses.size()) {
    if (std::isfinite(w.splits[i])) {  // a turn in place: keep it
      out.poses.push_back(w.poses[i + 1]);
      out.splits.push_back(w.splits[i]);
      ++i;
      continue;
    }
    std::size_t end = i + 1;  // the run of translation legs i .. end-1
    while (end + 1 < w.poses.size() && !std::isfinite(w.splits[end])) ++end;
    std::size_t j = end;
    while (j > i + 1 && !validator.translation_clear(w.poses[i].rotation, w.poses[i].position,
                                                     w.poses[j].position))
      --j;
    out.poses.push_back(w.poses[j]);
    out.splits.push_back(w.splits[i]);
    i = j;
  }
  return out;
}

namespace {

// The poses of one path being built: translations inside an inner component, turns between arcs.
class PathBuilder {
 public:
  PathBuilder(const ArcPartition& partition, ArcSlices& slices, const KPoint& start,
              const Rational& reach, const Deadline& deadline)
      : partition_(partition),
        slices_(slices),
        start_(start),
        reach_(reach),
        deadline_(deadline),
        at_(start) {}

  void begin(const Scene& scene, const std::optional<Point2>& release) {
    w_.poses.push_back(WitnessPose{scene.reference, identity_rotation(), 0.0});
    if (release) {  // first away from the contacts at the start
      w_.poses.push_back(WitnessPose{*release, identity_rotation(), 0.0});
      w_.splits.push_back(std::nan(""));
      at_ = to_kernel(*release);
    }
  }

  // Inside `component` of `arc`'s inner slice, from where the path is to `to`.
  void translate(std::size_t arc, std::size_t component, const KPoint& to) {
    const CoverArrangement& arrangement = slices_.slice(arc, ArcModel::Inner).arrangement;
    translate(arc, component, to, far_distance(arrangement, reach_, start_));
  }

  // The same, `far` being far_distance of that slice (the planner's box has half-width far + 2).
  void translate(std::size_t arc, std::size_t component, const KPoint& to, const FT& far) {
    const CoverArrangement& arrangement = slices_.slice(arc, ArcModel::Inner).arrangement;
    const FT half = far + 2;
    const auto waypoints =
        path_in_component(arrangement, component, at_, to, start_, half, deadline_);
    if (!waypoints) throw std::logic_error("no path inside an inner component");
    for (std::size_t i = 1; i < waypoints->size(); ++i) {
      w_.poses.push_back(WitnessPose{to_point((*waypoints)[i]), lifted(arc), theta_});
      w_.splits.push_back(std::nan(""));
    }
    at_ = to;
  }

  // Turn in place at the path's point from arc `from`'s sample to arc `to`'s; the arcs share the
  // boundary angle where the validator's bound switches. The arcs cover one period (the circle,
  // or 2 pi / k for a symmetric object), and the path's angle goes on across its end: the turn
  // is the short way round the period, and the poses carry the real rotation, the arc's sample
  // turned by as many periods as the angle has gone round (docs/theory.md, "Symmetric objects").
  void turn(std::size_t from, std::size_t to) {
    double boundary = 0;
    if (from != 0 && to != 0) {
      const Arc& a = partition_.arc(from);
      const Arc& b = partition_.arc(to);
      boundary = a.hi == b.lo ? a.hi : (b.hi == a.lo ? b.hi : partition_.period_up());
    }
    const double period = partition_.period_down();
    const double split = theta_ + std::remainder(boundary - estimate(from), period);
    theta_ += std::remainder(estimate(to) - estimate(from), period);
    w_.poses.push_back(WitnessPose{to_point(at_), lifted(to), theta_});
    w_.splits.push_back(split);
  }

  // Out of the escaping component: to its farthest vertex, or beyond every vertex when unbounded.
  void leave(std::size_t arc, std::size_t component) {
    const ArcSlice& last = slices_.slice(arc, ArcModel::Inner);
    const FT far = far_distance(last.arrangement, reach_, start_);
    const KPoint target = slices_.summary(arc, ArcModel::Inner).components[component].unbounded
                              ? KPoint(start_.x() + far, start_.y())
                              : last.arrangement.farthest_vertex(component, start_);
    translate(arc, component, target, far);
  }

  EscapeWitness take() { return std::move(w_); }

 private:
  double estimate(std::size_t arc) const {
    return arc == 0 ? 0.0 : partition_.arc(arc).sample.angle_estimate();
  }

  // `arc`'s sample turned by the periods the path's angle has gone round to reach it.
  ExactRotation lifted(std::size_t arc) const {
    const int k = partition_.symmetry();
    const long turns = std::lround((theta_ - estimate(arc)) / partition_.period_down());
    return turned_by_symmetry(partition_.arc(arc).sample, k, turns);
  }

  const ArcPartition& partition_;
  ArcSlices& slices_;
  KPoint start_;
  Rational reach_;
  const Deadline& deadline_;
  KPoint at_;
  double theta_ = 0;
  EscapeWitness w_;
};

}  // namespace

EscapeWitness witness_along(const ArcSearch& inner, const ArcPartition& partition,
                            ArcSlices& slices, const Scene& scene,
                            const std::optional<Point2>& release, const Rational& reach,
                            const Deadline& deadline) {
  std::vector<long> chain;
  for (long n = inner.escaping_node; n >= 0; n = inner.parent[static_cast<std::size_t>(n)])
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  PathBuilder path(partition, slices, to_kernel(scene.reference), reach, deadline);
  path.begin(scene, release);
  for (std::size_t j = 1; j < chain.size(); ++j) {
    const ArcNode prev = inner.nodes[static_cast<std::size_t>(chain[j - 1])];
    const ArcNode n = inner.nodes[static_cast<std::size_t>(chain[j])];
    path.translate(prev.arc, prev.component, inner.via[static_cast<std::size_t>(chain[j])]);
    path.turn(prev.arc, n.arc);
  }
  const ArcNode last = inner.nodes[static_cast<std::size_t>(inner.escaping_node)];
  path.leave(last.arc, last.component);
  return path.take();
}

}  // namespace cagecheck::detail
