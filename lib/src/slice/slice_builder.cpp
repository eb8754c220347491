#include "slice/slice_builder.hpp"

#include "geometry/eroded_triangle.hpp"
#include "geometry/exact_bounds.hpp"
#include "geometry/ring_geometry.hpp"
#include "geometry/rotation_core.hpp"
#include "slice/cobstacle.hpp"
#include "slice/holed_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace cagecheck::detail {
SliceBuilder::SliceBuilder(const Scene& scene, std::optional<Ring> forbidden)
    : scene_(scene), forbidden_(std::move(forbidden)) {
  const PolygonWithHoles body = geom::body_frame(scene.object, scene.reference);
  body_ = body;
  convex_with_convex_holes_ = convex_with_convex_holes(body);
  body_triangles_ = triangulate(body);
  holed_ = holed_body(body);
  for (const Obstacle& o : scene.obstacles)
    obstacle_triangles_.push_back(triangulate({o.vertices, {}}));
  Rational max_squared = 0;
  for (const Point2& p : body.outer)
    max_squared = std::max(max_squared, Rational(p.x * p.x + p.y * p.y));
  rho_ = sqrt_upper(max_squared);
}

Rational SliceBuilder::rounding_margin(const Robot& robot) const {
  // Placing a vertex in interval arithmetic is off by a few units of 2^-52 of its coordinates,
  // which are at most |c|_1 + r + rho: 2^-36 of the power of two above that leaves ample room
  // (rounded_shape.hpp checks each vertex against it). Per robot, so that a far robot does not
  // widen the margin of the near ones (which would shrink them out of the outer model), and
  // in powers of sixteen, so that robots of one radius and class share their shapes: a robot
  // shape is a union of the body's convex sums, the dearest step of a fine arc's slice, and
  // robots a unit or two from the reference point fell into two classes (a margin up to sixteen
  // times what the rounding needs, 2^-32 of the reach, takes nothing a proof could see).
  const double reach = 1 + to_double(rho_) + std::fabs(to_double(robot.center.x)) +
                       std::fabs(to_double(robot.center.y)) + to_double(robot.radius);
  int exponent = 0;
  std::frexp(reach, &exponent);         // reach < 2^exponent
  exponent = 4 * ((exponent + 3) / 4);  // up to a multiple of 4 (exponent >= 1: reach >= 1)
  Rational margin(1);
  if (exponent - 36 >= 0) {
    mpq_mul_2exp(margin.get_mpq_t(), margin.get_mpq_t(), static_cast<mp_bitcnt_t>(exponent - 36));
  } else {
    mpq_div_2exp(margin.get_mpq_t(), margin.get_mpq_t(), static_cast<mp_bitcnt_t>(36 - exponent));
  }
  return margin;
}

const std::vector<Ring>& SliceBuilder::body_pieces() const {
  // On first use: a verify that slides the object straight out builds no slice.
  if (!body_pieces_) body_pieces_ = merged_convex(body_triangles_);
  return *body_pieces_;
}

namespace {

// Each C-obstacle (a set of regions with consistent labels) clipped to the model's window on its
// own; where its position is degenerate for the clip, it stays whole, which is as valid.
// Returns whether it was clipped.
bool append_shape(std::vector<BoundarySegment>& out, const std::vector<BoundarySegment>& shape,
                  const SliceModel& model) {
  if (model.window) {
    if (const auto clipped = clipped_to_window(shape, *model.window)) {
      out.insert(out.end(), clipped->begin(), clipped->end());
      return true;
    }
  }
  out.insert(out.end(), shape.begin(), shape.end());
  return false;
}

// A robot's footprint: its shape's corners as placed, and whether the slice clipped it.
RobotFootprint footprint_of(const std::vector<BoundarySegment>& shape, bool clipped) {
  RobotFootprint f;
  f.clipped = clipped;
  f.corners.reserve(2 * shape.size());
  for (const BoundarySegment& s : shape) {
    f.corners.push_back(s.source);
    f.corners.push_back(s.target);
  }
  return f;
}

// An inner model's window: everything outside a box just inside it covered, by a frame from
// there to a box just outside it (beyond the frame is free and unbounded, so never reached from
// inside). The window's own lines lie inside the frame: the stretches of them that clipped
// C-obstacles leave on their boundary are covered, not free slits. The frame's lines are
// multiples of 2^-20 apart from the window's, which are themselves (cage_bounds.cpp), so its
// corners are exact doubles too.
void append_frame(std::vector<BoundarySegment>& out, const Window& w) {
  const double half =
      std::min(CGAL::to_double(w.hi.x() - w.lo.x()), CGAL::to_double(w.hi.y() - w.lo.y())) / 2;
  const double step = std::max(0x1p-20, std::ldexp(std::floor(std::ldexp(half / 256, 20)), -20));
  const FT d(step);
  const auto box = [](const FT& x0, const FT& y0, const FT& x1, const FT& y1) {
    return std::array<KPoint, 4>{KPoint(x0, y0), KPoint(x1, y0), KPoint(x1, y1), KPoint(x0, y1)};
  };
  const auto outside = box(w.lo.x() - d, w.lo.y() - d, w.hi.x() + d, w.hi.y() + d);
  const auto inside = box(w.lo.x() + d, w.lo.y() + d, w.hi.x() - d, w.hi.y() - d);
  for (std::size_t k = 0; k < 4; ++k) {
    // The frame to the left of each: outer box counter-clockwise, inner box clockwise.
    out.push_back(BoundarySegment{outside[k], outside[(k + 1) % 4], 1, 0});
    out.push_back(BoundarySegment{inside[(k + 1) % 4], inside[k], 1, 0});
  }
}

}  // namespace

std::vector<BoundarySegment> SliceBuilder::segments(const ExactRotation& rotation,
                                                    const SliceModel& model,
                                                    const Deadline& deadline,
                                                    std::vector<RobotFootprint>* footprints) const {
  std::vector<BoundarySegment> out;
  append_obstacles(out, rotation, model, deadline);
  append_robots(out, rotation, model, deadline, footprints);
  if (model.disc == DiscBound::Circumscribed && model.window) append_frame(out, *model.window);
  if (forbidden_) {
    // The same set at every orientation and under every model: it is exact.
    std::vector<BoundarySegment> region;
    append_piece_boundary(to_kernel(*forbidden_), region);
    append_shape(out, region, model);
  }
  return out;
}

// Obstacles: eroded (outer) or dilated (inner) by epsilon, then summed with -R A.
void SliceBuilder::append_obstacles(std::vector<BoundarySegment>& out,
                                    const ExactRotation& rotation, const SliceModel& model,
                                    const Deadline& deadline) const {
  if (obstacle_triangles_.empty()) return;  // (and no rotation cores made for them)
  const bool outer = model.disc == DiscBound::Inscribed;
  const bool cored = outer && model.spread && !turning_body(model).empty();
  const bool swept = !outer && model.spread;
  const int dilation_vertices = std::max(8, model.disc_vertices / 2);
  // -R A, for the obstacles only (robot shapes are cached at theta = 0 and placed below), and
  // -R T for the body's rotation cores or swept hulls T: once for all obstacles.
  const std::vector<ConvexPiece> reflected = reflected_rotated(body_pieces(), rotation);
  const std::vector<ConvexPiece> reflected_turning =
      cored || swept ? reflected_rotated(turning_body(model), rotation)
                     : std::vector<ConvexPiece>{};
  for (const auto& triangles : obstacle_triangles_) {
    deadline.check();
    std::vector<Ring> modelled;
    for (const Ring& t : triangles) {
      if (outer) {
        if (auto e = eroded_triangle(t, model.epsilon)) modelled.push_back(*e);
      } else {
        modelled.push_back(t);
      }
    }
    if (modelled.empty() && !cored) continue;
    std::vector<BoundarySegment> boundary;
    if (swept) {
      // The whole obstacle against the body's swept hull, which holds the body at every
      // orientation of the arc (docs/theory.md, "Rotation cores").
      boundary = obstacle_shape_boundary(modelled, reflected_turning, deadline);
    } else if (!outer && model.epsilon > 0) {
      const ConvexPiece grow = to_kernel(
          disc_polygon(model.epsilon, directions(dilation_vertices), DiscBound::Circumscribed));
      std::vector<ConvexPiece> grown;
      for (const ConvexPiece& s : reflected) grown.push_back(convex_sum(s, grow));
      boundary = obstacle_shape_boundary(modelled, grown, deadline);
    } else if (cored) {
      // The eroded obstacle against the object, and the whole obstacle against the object's
      // rotation core: each is covered at every orientation of the arc (docs/theory.md,
      // "Rotation cores"), so their union is.
      std::vector<ConvexPiece> pieces;
      append_obstacle_sums(modelled, reflected, pieces, deadline);
      append_obstacle_sums(triangles, reflected_turning, pieces, deadline);
      boundary = union_of_pieces(pieces, deadline);
    } else {
      boundary = obstacle_shape_boundary(modelled, reflected, deadline);
    }
    append_shape(out, boundary, model);
  }
}

const DiscDirections& SliceBuilder::directions(int vertices) const {
  auto it = disc_directions_.find(vertices);
  if (it == disc_directions_.end()) it = disc_directions_.emplace(vertices, vertices).first;
  return it->second;
}

const std::vector<Ring>& SliceBuilder::turning_body(const SliceModel& model) const {
  const ExactRotation& spread = model.spread.value();
  const bool outer = model.disc == DiscBound::Inscribed;
  const auto key = std::make_tuple(outer, spread.cos, spread.sin);
  auto it = turning_.find(key);
  if (it == turning_.end()) {
    std::vector<Ring> pieces;
    for (const Ring& piece : body_pieces()) {
      if (auto p = outer ? rotation_core(piece, spread) : swept_hull(piece, spread))
        pieces.push_back(std::move(*p));
    }
    it = turning_.emplace(key, std::move(pieces)).first;
  }
  return it->second;
}

const HoledTurning* SliceBuilder::holed_turning_of(const SliceModel& model) const {
  if (!holed_) return nullptr;
  const ExactRotation& spread = model.spread.value();
  const bool outer = model.disc == DiscBound::Inscribed;
  const auto key = std::make_tuple(outer, spread.cos, spread.sin);
  auto it = holed_turning_.find(key);
  if (it == holed_turning_.end())
    it = holed_turning_.emplace(key, holed_turning(*holed_, spread, outer)).first;
  return it->second ? &*it->second : nullptr;
}

// The shape -A + P(radius) at theta = 0, united with -T + P(turning_radius) for a spread, T the
// body's rotation cores (outer) or swept hulls (inner): each part is covered at every orientation
// of the arc (outer), or holds everything covered at one (inner) (docs/theory.md, "Rotation
// cores"), so their union does. A radius <= 0 leaves its part out. A body with convex holes builds
// each part from its filled outline and its holes where it can (holed_body.hpp; docs/theory.md,
// "Objects with convex holes"), from its convex pieces otherwise.
SliceBuilder::RobotShape& SliceBuilder::robot_shape(const Rational& radius,
                                                    const Rational& turning_radius,
                                                    const SliceModel& model,
                                                    const Deadline& deadline) const {
  const ExactRotation spread = model.spread.value_or(identity_rotation());
  const ShapeKey key{radius,     turning_radius, static_cast<int>(model.disc), model.disc_vertices,
                     spread.cos, spread.sin};
  auto cached = shapes_.find(key);
  if (cached != shapes_.end()) return cached->second;
  std::vector<std::vector<BoundarySegment>> regions;
  if (radius > 0) regions.push_back(body_sum(radius, model, deadline));
  if (model.spread && turning_radius > 0) {
    std::vector<std::vector<BoundarySegment>> turning =
        turning_sums(turning_radius, model, deadline);
    for (auto& r : turning) regions.push_back(std::move(r));
  }
  return shapes_.emplace(key, RobotShape{union_of_regions(regions, deadline), std::nullopt})
      .first->second;
}

// -A + P(radius): the filled outline less its holes, or the union of the convex pieces' sums.
std::vector<BoundarySegment> SliceBuilder::body_sum(const Rational& radius, const SliceModel& model,
                                                    const Deadline& deadline) const {
  const RobotDisc disc{radius, directions(model.disc_vertices), model.disc};
  if (holed_) {
    if (auto sum = holed_sum(*holed_, disc, deadline)) return std::move(*sum);
  }
  const ConvexPiece p = to_kernel(disc_polygon(radius, disc.directions, disc.bound));
  std::vector<ConvexPiece> sums;
  for (const ConvexPiece& t : reflected_rotated(body_pieces(), identity_rotation()))
    sums.push_back(convex_sum(t, p));
  return union_of_pieces(sums, deadline);
}

// -T + P(turning_radius) for the model's spread, as regions to unite. The cores' and hulls' sides
// facing a robot lose only their sag (docs/theory.md, "Rotation cores"): a disc polygon reaching
// the circle at each side's normal offsets the side by the full radius, so its corners need only
// keep up with epsilon around the body's corners.
std::vector<std::vector<BoundarySegment>> SliceBuilder::turning_sums(
    const Rational& turning_radius, const SliceModel& model, const Deadline& deadline) const {
  const RobotDisc disc{turning_radius, directions(model.disc_vertices), model.disc};
  if (const HoledTurning* turning = holed_turning_of(model)) {
    if (model.disc != DiscBound::Inscribed) return {holed_swept(*turning, disc, deadline)};
    if (auto regions = holed_cores(*turning, disc)) return std::move(*regions);
  }
  std::vector<std::vector<BoundarySegment>> regions;
  for (const Ring& piece : turning_body(model)) {
    const ConvexPiece p = to_kernel(
        disc_polygon(turning_radius, disc.directions, disc.bound, reflected_normals(piece)));
    regions.emplace_back();
    append_piece_boundary(convex_sum(reflected_rotated({piece}, identity_rotation()).front(), p),
                          regions.back());
  }
  return regions;
}

// Robots: one shape per modelled radius, placed at each centre with rounded vertices where the
// model allows it (rounded_shape.hpp), otherwise rotated exactly and translated (docs/theory.md,
// "Configuration space and slices").
void SliceBuilder::append_robots(std::vector<BoundarySegment>& out, const ExactRotation& rotation,
                                 const SliceModel& model, const Deadline& deadline,
                                 std::vector<RobotFootprint>* footprints) const {
  if (footprints) footprints->assign(scene_.robots.size(), RobotFootprint{});
  std::size_t index = 0;
  const bool outer = model.disc == DiscBound::Inscribed;
  const FT c = to_ft(rotation.cos);
  const FT sn = to_ft(rotation.sin);
  const bool identity = rotation.cos == 1 && rotation.sin == 0;
  auto turn = [&](const KPoint& p) {
    return KPoint(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
  };
  const bool rounded = model.rounded_robots && model.epsilon > 0;
  const bool turning = model.spread.has_value();
  std::map<std::pair<Rational, Rational>, std::vector<BoundarySegment>> rotated_shape;
  for (const Robot& robot : scene_.robots) {
    deadline.check();
    const std::size_t i = index++;
    const auto place = [&](const std::vector<BoundarySegment>& placed) {
      const bool clipped = append_shape(out, placed, model);
      if (footprints) (*footprints)[i] = footprint_of(placed, clipped);
    };
    if (outer && turning) append_hole_ring(out, robot, rotation, model);
    const Rational margin = rounded ? rounding_margin(robot) : Rational(0);
    const Rational moved = model.epsilon + margin;
    // With a spread the outer model adds the robot at full size against the rotation core, and
    // the inner model holds the robot at full size against the swept hull alone (it lies in the
    // body grown by epsilon, so the grown robot adds nothing); both less or plus the rounding
    // margin.
    const Rational radius = outer     ? Rational(robot.radius - moved)
                            : turning ? Rational(0)
                                      : Rational(robot.radius + moved);
    const Rational turning_radius = !turning ? Rational(0)
                                    : outer  ? Rational(robot.radius - margin)
                                             : Rational(robot.radius + margin);
    if (radius <= 0 && turning_radius <= 0) continue;  // shrunk away: no constraint (outer set)
    RobotShape& shape = robot_shape(radius, turning_radius, model, deadline);
    if (shape.exact.empty()) continue;  // nothing of the body left at this spread
    if (rounded) {
      if (!shape.rounded) shape.rounded.emplace(shape.exact, to_double(margin));
      if (auto placed = shape.rounded->placed(rotation, robot.center)) {
        place(*placed);
        continue;
      }
    }
    auto it = rotated_shape.find({radius, turning_radius});
    if (it == rotated_shape.end()) {
      std::vector<BoundarySegment> turned = shape.exact;
      if (!identity) {
        for (BoundarySegment& seg : turned) {
          seg.source = turn(seg.source);
          seg.target = turn(seg.target);
        }
      }
      it = rotated_shape.emplace(std::make_pair(radius, turning_radius), std::move(turned)).first;
    }
    place(translated(it->second, to_kernel(robot.center) - CGAL::ORIGIN));
  }
}

// A robot whose centre lies in one of the object's holes at the file's pose gets the plate
// around its holes as one more covered set (hole_ring.hpp): c - R Y, covered at every orientation
// of the arc (docs/theory.md, "A robot in a hole"). Elsewhere the robot's own shape covers what it
// would.
void SliceBuilder::append_hole_ring(std::vector<BoundarySegment>& out, const Robot& robot,
                                    const ExactRotation& rotation, const SliceModel& model) const {
  if (!convex_with_convex_holes_) return;
  const Point2 at_start{robot.center.x - scene_.reference.x, robot.center.y - scene_.reference.y};
  if (std::none_of(body_.holes.begin(), body_.holes.end(), [&](const Ring& h) {
        return geom::side_of_ring(at_start, h) == geom::Side::Inside;
      }))
    return;
  const ExactRotation& spread = model.spread.value();
  const auto key = std::make_tuple(robot.radius, spread.cos, spread.sin);
  auto it = hole_rings_.find(key);
  if (it == hole_rings_.end())
    it = hole_rings_.emplace(key, hole_ring(body_, robot.radius, spread)).first;
  if (!it->second) return;
  // y -> c - R y: a turn by pi and `rotation`, both keep counter-clockwise rings so.
  const FT c = to_ft(rotation.cos), sn = to_ft(rotation.sin);
  const KPoint centre = to_kernel(robot.center);
  const auto placed = [&](const Point2& y) {
    const FT x = to_ft(y.x), yy = to_ft(y.y);
    return KPoint(centre.x() - (c * x - sn * yy), centre.y() - (sn * x + c * yy));
  };
  std::vector<BoundarySegment> ring;
  const Ring& o = it->second->outer;
  for (std::size_t i = 0; i < o.size(); ++i)
    ring.push_back(BoundarySegment{placed(o[i]), placed(o[(i + 1) % o.size()]), 1, 0});
  // The holes' edges traversed clockwise: the region's interior to their left.
  for (const Ring& h : it->second->holes) {
    for (std::size_t i = 0; i < h.size(); ++i)
      ring.push_back(BoundarySegment{placed(h[(i + 1) % h.size()]), placed(h[i]), 1, 0});
  }
  append_shape(out, ring, model);
}

}  // namespace cagecheck::detail
