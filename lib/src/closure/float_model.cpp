#include "closure/float_model.hpp"

#include "geometry/ring_geometry.hpp"

#include <algorithm>

namespace cagecheck::detail {
namespace {

Vec to_vec(const Point2& p) {
  return {to_double(p.x), to_double(p.y)};
}

}  // namespace

namespace {

double squared_distance_to_segment(Vec p, Vec a, Vec b) {
  const Vec d = b - a, q = p - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(q, d) / len2, 0.0, 1.0) : 0.0;
  const double x = q.x - t * d.x, y = q.y - t * d.y;
  return x * x + y * y;
}

}  // namespace

double distance_to_segment(Vec p, Vec a, Vec b) {
  return std::sqrt(squared_distance_to_segment(p, a, b));
}

Vec closest_on_segment(Vec p, Vec a, Vec b) {
  const Vec d = b - a, q = p - a;
  const double len2 = dot(d, d);
  const double t = len2 > 0 ? std::clamp(dot(q, d) / len2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

double segment_distance(Vec a, Vec b, Vec c, Vec d) {
  const double abc = cross(b - a, c - a), abd = cross(b - a, d - a);
  const double cda = cross(d - c, a - c), cdb = cross(d - c, b - c);
  if (((abc > 0 && abd < 0) || (abc < 0 && abd > 0)) &&
      ((cda > 0 && cdb < 0) || (cda < 0 && cdb > 0)))
    return 0;
  return std::sqrt(
      std::min({squared_distance_to_segment(a, c, d), squared_distance_to_segment(b, c, d),
                squared_distance_to_segment(c, a, b), squared_distance_to_segment(d, a, b)}));
}

bool inside_ring(Vec p, const std::vector<Vec>& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec a = ring[j], b = ring[i];
    if ((a.y > p.y) != (b.y > p.y) && (cross(b - a, p - a) > 0) == (b.y > a.y)) in = !in;
  }
  return in;
}

bool FloatModel::inside_object(Vec p) const {
  if (!inside_ring(p, rings[0])) return false;
  for (std::size_t h = 1; h < rings.size(); ++h) {
    if (inside_ring(p, rings[h])) return false;
  }
  return true;
}

double FloatModel::distance_to_object(Vec p) const {
  if (inside_object(p)) return -1;
  // Squared distances, one root at the end (a root per edge was most of a full turn's plan).
  double best = HUGE_VAL;
  for (const auto& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      best = std::min(best, squared_distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return std::sqrt(best);
}

// Robots and obstacles are turned back into the body frame instead of turning the object. A
// robot farther than rho + r + the best clearance so far (or the cap) cannot lower it.
double FloatModel::clearance_at(Vec offset, double angle, double cap) const {
  double c = cap;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec d = centres[i] - offset;
    if (norm(d) - rho - radii[i] >= c) continue;
    c = std::min(c, distance_to_object(rotated(d, -angle)) - radii[i]);
  }
  for (std::size_t j = 0; j < obstacles.size(); ++j) {
    const auto& o = obstacles[j];
    const auto& [centre, reach] = obstacle_discs[j];
    if (norm(centre - offset) - reach - rho >= c) continue;
    std::vector<Vec> turned;
    for (const Vec& v : o) turned.push_back(rotated(v - offset, -angle));
    // Containment either way, then every pair of edges (which holds the vertex distances).
    for (const Vec& v : turned) {
      if (inside_object(v)) return -1;
    }
    for (const Vec& v : rings[0]) {
      if (inside_ring(v, turned)) return -1;
    }
    for (std::size_t i = 0; i < turned.size(); ++i) {
      const Vec a = turned[i], b = turned[(i + 1) % turned.size()];
      for (const auto& ring : rings) {
        for (std::size_t j = 0; j < ring.size(); ++j) {
          const double d = segment_distance(a, b, ring[j], ring[(j + 1) % ring.size()]);
          if (d <= 0) return -1;
          c = std::min(c, d);
        }
      }
    }
  }
  return c;
}

FloatModel float_model_of(const Scene& scene) {
  FloatModel m;
  const PolygonWithHoles body = geom::body_frame(scene.object, scene.reference);
  std::vector<Vec> outer;
  for (const Point2& p : body.outer) outer.push_back(to_vec(p));
  m.rings.push_back(outer);
  for (const Ring& h : body.holes) {
    std::vector<Vec> ring;
    for (const Point2& p : h) ring.push_back(to_vec(p));
    m.rings.push_back(ring);
  }
  for (const Vec& v : outer) m.rho = std::max(m.rho, std::hypot(v.x, v.y));
  const Vec start = to_vec(scene.reference);
  for (const Robot& r : scene.robots) {
    m.centres.push_back(to_vec(r.center) - start);
    m.radii.push_back(to_double(r.radius));
  }
  for (const Obstacle& o : scene.obstacles) {
    std::vector<Vec> ring;
    for (const Point2& p : o.vertices) ring.push_back(to_vec(p) - start);
    Vec centre{0, 0};
    for (const Vec& v : ring) centre = centre + (1.0 / static_cast<double>(ring.size())) * v;
    double reach = 0;
    for (const Vec& v : ring) reach = std::max(reach, norm(v - centre));
    m.obstacle_discs.emplace_back(centre, reach * (1 + 1e-12));
    m.obstacles.push_back(ring);
  }
  return m;
}

}  // namespace cagecheck::detail
