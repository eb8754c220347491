// The boundary segments of one slice's C-obstacles, for a fixed exact rotation and a model of
// the robots and obstacles (docs/theory.md, slices and arcs). Shared by `slice` and `verify`.
#pragma once

#include "slice/cover_arrangement.hpp"
#include "slice/hole_ring.hpp"
#include "slice/holed_body.hpp"
#include "slice/rounded_shape.hpp"
#include "slice/window_clip.hpp"

#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>

#include <map>
#include <optional>
#include <tuple>
#include <vector>

namespace cagecheck::detail {

/// How robots and obstacles are modelled in a slice that must hold for every orientation of an
/// arc around the sample (docs/theory.md, "Over every orientation", Lemma: points move at most
/// epsilon):
/// - outer (Inscribed): robots of radius r - epsilon as inscribed polygons (dropped when
///   r <= epsilon), obstacles eroded by epsilon: a free set containing F(theta);
/// - inner (Circumscribed): robots of radius r + epsilon as circumscribed polygons, obstacles
///   dilated by a circumscribed epsilon-polygon: a free set inside F(theta).
/// epsilon = 0 gives the two bounds of the exact slice at the sample.
/// An outer model may also clip its C-obstacles to a window about the start (window_clip.hpp):
/// still a free set containing F(theta), with everything outside the window free. An inner model
/// with a window clips them too and covers a frame from a box just inside the window to one just
/// outside it: within the window, a free set inside F(theta) (all of F(theta) within the inner
/// box); beyond the frame lies the free, unbounded outside, which claims nothing and which no
/// path from inside the frame reaches.
/// With `rounded_robots` and epsilon > 0, robot shapes are placed with floating-point vertices
/// (rounded_shape.hpp) and their radius moved by rounding_margin() to make room for it: still a
/// superset (outer) or subset (inner) of F(theta), not the exact slice at the sample.
/// With a `spread` (an exact rotation whose angle bounds every angle of the arc from the sample),
/// an outer model's robot C-obstacle also holds the robot at full radius against the object's
/// rotation core (rotation_core.hpp), which stays inside the object through the whole arc: the
/// union of both is still covered at every orientation of the arc, and far larger where the
/// object's sides face the robots. An inner model then holds robots and obstacles at full size
/// against the object's swept hull, which holds the object at every orientation of the arc
/// (docs/theory.md, "Rotation cores").
struct SliceModel {
  DiscBound disc = DiscBound::Inscribed;
  Rational epsilon{0};
  int disc_vertices = 32;
  std::optional<Window> window;  ///< outside it: free (outer models) or covered (inner models)
  bool rounded_robots = false;
  std::optional<ExactRotation> spread = std::nullopt;
};

/// Where one robot's C-obstacle lies in a slice: the corners of its shape as placed (before any
/// window clips it), and whether the slice uses it clipped to the model's window. Empty corners:
/// the robot is not in the slice (shrunk away).
struct RobotFootprint {
  std::vector<KPoint> corners;
  bool clipped = false;
};

class SliceBuilder {
 public:
  /// `forbidden`: a convex counter-clockwise region of the reference point's plane forbidden in
  /// every slice under every model (the energy ceiling, VerifyOptions::ceiling), or none.
  explicit SliceBuilder(const Scene& scene, std::optional<Ring> forbidden = std::nullopt);

  /// All C-obstacle boundary segments of the slice at `rotation` under `model`; `deadline` is
  /// checked between robots and obstacles.
  /// With `footprints`, also each robot's footprint (one per robot of the scene, in order).
  std::vector<BoundarySegment> segments(const ExactRotation& rotation, const SliceModel& model,
                                        const Deadline& deadline = {},
                                        std::vector<RobotFootprint>* footprints = nullptr) const;
  /// The object is one convex piece and the scene has no obstacles and no forbidden region: then
  /// every C-obstacle of a slice is one robot's, convex at every orientation (the robot's disc
  /// against the turned object), so that the hull of two footprints of one robot from arcs
  /// that share an orientation lies in its C-obstacle there (docs/theory.md, "Links through
  /// hulls").
  bool robots_alone_convex() const {
    return obstacle_triangles_.empty() && !forbidden_ && body_pieces().size() == 1;
  }

  const std::vector<Ring>& body_triangles() const { return body_triangles_; }
  const std::vector<std::vector<Ring>>& obstacle_triangles() const { return obstacle_triangles_; }
  /// A rational upper bound on the object's radius about its reference point (rho, section 4).
  const Rational& rho() const { return rho_; }
  /// How far the rounded shape of `robot` may move (a power of two, so exact as a double): far
  /// above the rounding error of placing its vertices, far below any geometry that decides a
  /// verdict (2^-36 of its distance from the origin, in the scene's own units).
  Rational rounding_margin(const Robot& robot) const;

 private:
  const Scene& scene_;
  std::optional<Ring> forbidden_;
  std::vector<Ring> body_triangles_;  // object in its body frame, reference at the origin
  mutable std::optional<std::vector<Ring>> body_pieces_;  // merged convex pieces, for sums
  const std::vector<Ring>& body_pieces() const;
  // The two halves of segments(): obstacles (eroded or dilated, summed with -R A) and robots.
  void append_obstacles(std::vector<BoundarySegment>& out, const ExactRotation& rotation,
                        const SliceModel& model, const Deadline& deadline) const;
  void append_robots(std::vector<BoundarySegment>& out, const ExactRotation& rotation,
                     const SliceModel& model, const Deadline& deadline,
                     std::vector<RobotFootprint>* footprints) const;
  std::vector<std::vector<Ring>> obstacle_triangles_;
  Rational rho_;
  // Robot shapes -A + P at theta = 0 (and -core + P' for a spread), by (radius, core radius,
  // disc bound, corners, spread). A shape at rotation R is R applied to it: R(-A + P) = -RA + RP,
  // and RP is still inscribed (circumscribed) in the disc (rotating a precomputed sum keeps an
  // inscribed polygon inscribed).
  struct RobotShape {
    std::vector<BoundarySegment> exact;
    std::optional<RoundedShape> rounded;  // built on first rounded placement
  };
  // Disc polygons' corner directions by corner count: the same for every radius, and dearer to
  // make than the polygons (their angles are bounded in MPFR).
  mutable std::map<int, DiscDirections> disc_directions_;
  const DiscDirections& directions(int vertices) const;
  using ShapeKey = std::tuple<Rational, Rational, int, int, Rational, Rational>;
  mutable std::map<ShapeKey, RobotShape> shapes_;
  // The rotation cores (outer) or swept hulls (inner) of the body's convex pieces, by model and
  // spread (cos, sin).
  mutable std::map<std::tuple<bool, Rational, Rational>, std::vector<Ring>> turning_;
  const std::vector<Ring>& turning_body(const SliceModel& model) const;
  // The body in its frame (for the plate around a hole), and the rings built from it by radius
  // and spread (cos, sin): empty where hole_ring gives none.
  PolygonWithHoles body_;
  bool convex_with_convex_holes_ = false;  // of body_: whether hole rings can serve at all
  mutable std::map<std::tuple<Rational, Rational, Rational>, std::optional<HoleRing>> hole_rings_;
  void append_hole_ring(std::vector<BoundarySegment>& out, const Robot& robot,
                        const ExactRotation& rotation, const SliceModel& model) const;
  RobotShape& robot_shape(const Rational& radius, const Rational& turning_radius,
                          const SliceModel& model, const Deadline& deadline) const;
  // The two parts of a robot shape (robot_shape), built from holed_ where it serves.
  std::vector<BoundarySegment> body_sum(const Rational& radius, const SliceModel& model,
                                        const Deadline& deadline) const;
  std::vector<std::vector<BoundarySegment>> turning_sums(const Rational& turning_radius,
                                                         const SliceModel& model,
                                                         const Deadline& deadline) const;
  // The body as its filled outline and convex holes, when its holes are all convex, and what its
  // turning parts take from each spread, by model and spread (cos, sin), like turning_.
  std::optional<HoledBody> holed_;
  mutable std::map<std::tuple<bool, Rational, Rational>, std::optional<HoledTurning>>
      holed_turning_;
  const HoledTurning* holed_turning_of(const SliceModel& model) const;
};

}  // namespace cagecheck::detail
