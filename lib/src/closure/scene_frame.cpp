#include "closure/scene_frame.hpp"

#include <cmath>
#include <limits>

namespace cagecheck::detail {

SceneFrame::SceneFrame(const Scene& scene) : origin_(scene.reference), unit_(object_extent(scene)) {
  if (unit_ <= 0) unit_ = 1;  // no valid scene: an object has area, so some vertex is off p0
}

Point2 SceneFrame::to_local(const Point2& p) const {
  return Point2{(p.x - origin_.x) / unit_, (p.y - origin_.y) / unit_};
}

Point2 SceneFrame::to_world(const Point2& p) const {
  return Point2{origin_.x + p.x * unit_, origin_.y + p.y * unit_};
}

Scene SceneFrame::local(const Scene& scene) const {
  Scene out = scene;
  auto move = [&](Ring& ring) {
    for (Point2& p : ring) p = to_local(p);
  };
  move(out.object.outer);
  for (Ring& h : out.object.holes) move(h);
  out.reference = Point2{0, 0};
  for (Robot& r : out.robots) r = Robot{to_local(r.center), r.radius / unit_};
  for (Obstacle& o : out.obstacles) move(o.vertices);
  if (out.threshold) *out.threshold /= unit_;
  return out;
}

EscapeWitness SceneFrame::to_world(EscapeWitness w) const {
  for (WitnessPose& p : w.poses) p.position = to_world(p.position);
  return w;
}

namespace {

// x as a double rounded up (down), never through a wrong-way rounding.
double up(const Rational& x) {
  const double d = x.get_d();  // truncates towards zero
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  return Rational(d) >= x ? d : std::nextafter(d, std::numeric_limits<double>::infinity());
}

double down(const Rational& x) {
  const double d = x.get_d();
  if (!std::isfinite(d)) return std::numeric_limits<double>::max();
  return Rational(d) <= x ? d : std::nextafter(d, -std::numeric_limits<double>::infinity());
}

}  // namespace

double SceneFrame::length_up(double local) const {
  if (!std::isfinite(local)) return local;
  return up(Rational(local) * unit_);
}

double SceneFrame::length_down(double local) const {
  if (!std::isfinite(local)) return local;
  return down(Rational(local) * unit_);
}

}  // namespace cagecheck::detail
