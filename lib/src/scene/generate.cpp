// Scene families (docs/generator.md). Doubles only choose the shapes; every coordinate is then
// rounded to 4 decimals and held exactly, and the exact penetration test vets the result.
#include <cagecheck/scene/generate.hpp>

#include "geometry/convex_pieces.hpp"
#include "geometry/ring_geometry.hpp"
#include "scene/penetration.hpp"

#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace cagecheck {
namespace {

// SplitMix64 seeding and xoshiro256** steps: fully specified, so streams are reproducible.
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t index, std::uint64_t family) {
    std::uint64_t x =
        seed * 0x9E3779B97F4A7C15ull ^ (index + 0x632BE59BD9B4E019ull) ^ (family << 48);
    for (auto& s : state_) s = splitmix(x);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_[4];
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t v, int k) { return (v << k) | (v >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
};

Rational exact4(double v) {
  const long long scaled = std::llround(v * 10000.0);
  Rational r(mpz_class(std::to_string(scaled)), mpz_class(10000));
  r.canonicalize();  // GMP requires canonical rationals for comparisons and arithmetic
  return r;
}

using Shape = std::vector<std::pair<double, double>>;

Ring to_ring(const Shape& s) {
  Ring r;
  for (const auto& [x, y] : s) r.push_back(Point2{exact4(x), exact4(y)});
  return geom::oriented(geom::without_repeated_vertices(r), true);
}

Shape convex_shape(Stream& rng) {
  const int k = rng.integer(3, 8);
  Shape s;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * (i + rng.uniform(-0.3, 0.3)) / k;
    s.emplace_back(std::cos(a), std::sin(a));
  }
  return s;
}

Shape star_shape(Stream& rng) {
  const int lobes = rng.integer(3, 8);
  const double inner = rng.uniform(0.4, 0.8);
  Shape s;
  for (int i = 0; i < 2 * lobes; ++i) {
    const double a = M_PI * (i + rng.uniform(-0.15, 0.15)) / lobes;
    const double r = i % 2 == 0 ? rng.uniform(0.9, 1.1) : inner;
    s.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return s;
}

Shape nonconvex_shape(Stream& rng) {
  const int kind = rng.integer(0, 2);
  const double t = rng.uniform(0.25, 0.5);  // wall thickness
  if (kind == 0) {                          // L
    return {{-1, -1}, {1, -1}, {1, -1 + 2 * t}, {-1 + 2 * t, -1 + 2 * t}, {-1 + 2 * t, 1}, {-1, 1}};
  }
  if (kind == 1) {  // C: a square ring opened on the right
    const double gap = rng.uniform(0.3, 0.8);
    return {{-1, -1},         {1, -1},          {1, -gap / 2},   {1 - t, -gap / 2},
            {1 - t, -1 + t},  {-1 + t, -1 + t}, {-1 + t, 1 - t}, {1 - t, 1 - t},
            {1 - t, gap / 2}, {1, gap / 2},     {1, 1},          {-1, 1}};
  }
  // Comb: a bar (y from -0.6 to -0.6 + t) with 2..4 teeth of width w up to y = 0.8.
  const int teeth = rng.integer(2, 4);
  const double w = 2.0 / (2 * teeth - 1);
  const double top = 0.8, bar = -0.6 + t;
  Shape s{{-1, -0.6}, {1, -0.6}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double x0 = -1 + 2 * i * w, x1 = x0 + w;
    s.emplace_back(x1, bar);
    s.emplace_back(x1, top);
    s.emplace_back(x0, top);
    s.emplace_back(x0, bar);
  }
  return s;
}

// Distance from the origin to the nearest edge line of a counter-clockwise convex shape
// (negative when the origin is outside).
double inradius(const Shape& s) {
  double best = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto [ax, ay] = s[i];
    const auto [bx, by] = s[(i + 1) % s.size()];
    const double len = std::hypot(bx - ax, by - ay);
    best = std::min(best, (ax * by - ay * bx) / len);
  }
  return best;
}

// Width of a shape (smallest extent over 360 directions) and its radius about the origin.
std::pair<double, double> width_and_radius(const Shape& s) {
  double width = 1e300, radius = 0;
  for (const auto& [x, y] : s) radius = std::max(radius, std::hypot(x, y));
  for (int k = 0; k < 360; ++k) {
    const double c = std::cos(M_PI * k / 360), d = std::sin(M_PI * k / 360);
    double lo = 1e300, hi = -1e300;
    for (const auto& [x, y] : s) {
      lo = std::min(lo, c * x + d * y);
      hi = std::max(hi, c * x + d * y);
    }
    width = std::min(width, hi - lo);
  }
  return {width, radius};
}

// n robots in a jittered ring whose gaps are `ratio` times `width`.
void add_ring(Scene& scene, Stream& rng, int n, double width, double reach, bool mixed_radii) {
  const double base = rng.uniform(0.15, 0.5);
  const double ratio = rng.uniform(0.8, 1.2);
  double ring = (ratio * width + 2 * base) / (2 * std::sin(M_PI / n));
  ring = std::max(ring, reach + base + 0.05);
  const double turn = rng.uniform(0, 2 * M_PI);
  for (int k = 0; k < n; ++k) {
    const double r = mixed_radii ? rng.uniform(0.6, 1.4) * base : base;
    const double a = turn + 2 * M_PI * (k + rng.uniform(-0.1, 0.1)) / n;
    const double d = ring * rng.uniform(0.97, 1.03);
    scene.robots.push_back(
        Robot{Point2{exact4(d * std::cos(a)), exact4(d * std::sin(a))}, exact4(r)});
  }
}

// Regular k-gon of circumradius r about (cx, cy), first corner at angle `phase`.
Shape regular_polygon(int k, double r, double phase, double cx = 0, double cy = 0) {
  Shape s;
  for (int i = 0; i < k; ++i)
    s.emplace_back(cx + r * std::cos(phase + 2 * M_PI * i / k),
                   cy + r * std::sin(phase + 2 * M_PI * i / k));
  return s;
}

Shape rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Two robots beyond `reach` of the origin, at random angles: they block nothing the scene's
// obstacles do not already block (the family is about thin obstacles; two keep every scene
// usable by the decentralized test).
void add_far_robots(Scene& scene, Stream& rng, double reach) {
  for (int k = 0; k < 2; ++k) {
    const double r = rng.uniform(0.2, 0.5);
    const double a = rng.uniform(0, 2 * M_PI), d = reach + r + rng.uniform(0.2, 1.0);
    scene.robots.push_back(
        Robot{Point2{exact4(d * std::cos(a)), exact4(d * std::sin(a))}, exact4(r)});
  }
}

// The `thin` family (issue 18): obstacles thinner than the epsilon of coarse arcs, where an
// outer model that erodes them wrongly blocks real free space.
// - keyhole: a square plate with a square cavity and a channel from it to the plate's edge,
//   around a fixed bar across the cavity; the plate spins about the bar when the bar's
//   circumradius is below the cavity's half-width, and slides off it when the bar is thinner
//   than the channel;
// - peg: a plate with a regular polygonal hole around a fixed regular polygonal peg, and a
//   threshold: turning about the peg moves the reference point, which may lie off the hole;
// - bars: a convex object among two to four robots and one to three thin bars.
Scene keyhole_scene(Stream& rng, Scene scene) {
  const double plate = rng.uniform(2, 4), h = rng.uniform(0.6, 1.2), w = rng.uniform(0.08, 0.4);
  const double t = rng.uniform(0.02, 0.3), half = rng.uniform(0.55, 0.98) * h;
  // The whole keyhole turned by a random angle, so that its edges are not axis-parallel.
  const double turn = rng.uniform(0, 2 * M_PI), c = std::cos(turn), sn = std::sin(turn);
  auto turned = [&](Shape shape) {
    for (auto& [x, y] : shape) std::tie(x, y) = std::make_pair(c * x - sn * y, sn * x + c * y);
    return shape;
  };
  scene.object.outer = to_ring(turned({{-plate, -plate},
                                       {plate, -plate},
                                       {plate, plate},
                                       {w / 2, plate},
                                       {w / 2, h},
                                       {h, h},
                                       {h, -h},
                                       {-h, -h},
                                       {-h, h},
                                       {-w / 2, h},
                                       {-w / 2, plate},
                                       {-plate, plate}}));
  const double dx = rng.uniform(-0.5, 0.5) * (h - half), dy = rng.uniform(-0.5, 0.5) * (h - t / 2);
  scene.obstacles.push_back(
      Obstacle{to_ring(turned(rectangle(dx - half, dy - t / 2, dx + half, dy + t / 2)))});
  scene.reference = Point2{0, 0};
  add_far_robots(scene, rng, plate * std::sqrt(2.0) + h);
  scene.name += " keyhole";
  return scene;
}

Scene peg_scene(Stream& rng, Scene scene) {
  const double plate = rng.uniform(2, 6);
  const int k = rng.integer(3, 6), m = rng.integer(3, 6);
  const double hole = rng.uniform(0.8, 1.5), inradius = hole * std::cos(M_PI / k);
  double peg = rng.uniform(0.5, 1.05) * inradius;
  const double hole_phase = rng.uniform(0, 2 * M_PI), peg_phase = rng.uniform(0, 2 * M_PI);
  scene.object.outer = to_ring(rectangle(-plate, -plate, plate, plate));
  scene.object.holes.push_back(
      geom::oriented(to_ring(regular_polygon(k, hole, hole_phase)), false));
  // The peg must lie in the hole at the pose: shrink it until it does (checked exactly).
  const std::vector<Ring> plate_triangles = detail::triangulate(scene.object);
  for (int attempt = 0;; ++attempt) {
    const Ring ring = to_ring(regular_polygon(m, peg, peg_phase));
    const std::vector<std::vector<Ring>> peg_triangles{detail::triangulate({ring, {}})};
    Scene probe = scene;
    probe.obstacles = {Obstacle{ring}};
    probe.robots.clear();
    if (detail::penetrations_at(probe, plate_triangles, peg_triangles, identity_rotation(),
                                Point2{0, 0})
            .empty()) {
      scene.obstacles.push_back(Obstacle{ring});
      break;
    }
    if (attempt == 50) throw std::logic_error("generate_scene: could not fit the peg in the hole");
    peg *= 0.95;
  }
  const double a = rng.uniform(0, 2 * M_PI), off = rng.uniform(0, 1.5);
  scene.reference = Point2{exact4(off * std::cos(a)), exact4(off * std::sin(a))};
  scene.threshold = exact4(rng.uniform(0.2, 2.5));
  add_far_robots(scene, rng, plate * std::sqrt(2.0) + off);
  scene.name += " peg";
  return scene;
}

Scene bars_scene(Stream& rng, Scene scene) {
  Shape shape = convex_shape(rng);
  const double scale = rng.uniform(0.8, 1.5);
  for (auto& [x, y] : shape) {
    x *= scale;
    y *= scale;
  }
  scene.object.outer = to_ring(shape);
  scene.reference = geom::area_centroid(scene.object);
  const auto [width, radius] = width_and_radius(shape);
  add_ring(scene, rng, rng.integer(2, 4), width, radius, false);
  const int bars = rng.integer(1, 3);
  for (int b = 0; b < bars; ++b) {
    const double a = rng.uniform(0, 2 * M_PI), d = radius + rng.uniform(0.02, 0.4);
    const double len = rng.uniform(0.5, 2.5), thick = rng.uniform(0.005, 0.06);
    const double cx = d * std::cos(a), cy = d * std::sin(a), ux = -std::sin(a), uy = std::cos(a);
    const double nx = std::cos(a), ny = std::sin(a);
    scene.obstacles.push_back(
        Obstacle{to_ring({{cx - ux * len / 2, cy - uy * len / 2},
                          {cx + ux * len / 2, cy + uy * len / 2},
                          {cx + ux * len / 2 + nx * thick, cy + uy * len / 2 + ny * thick},
                          {cx - ux * len / 2 + nx * thick, cy - uy * len / 2 + ny * thick}})});
  }
  scene.name += " bars";
  return scene;
}

Scene thin_scene(Stream& rng, Scene scene) {
  const int kind = rng.integer(0, 2);
  scene = kind == 0   ? keyhole_scene(rng, std::move(scene))
          : kind == 1 ? peg_scene(rng, std::move(scene))
                      : bars_scene(rng, std::move(scene));
  scene.reference_given = true;
  return scene;
}

// Vet exactly: push anything the object overlaps outwards until nothing is overlapped (a robot
// at the origin, in a hole, is halved instead).
Scene vetted(Scene scene) {
  const PolygonWithHoles body = geom::body_frame(scene.object, scene.reference);
  const std::vector<Ring> body_triangles = detail::triangulate(body);
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::vector<std::vector<Ring>> obstacle_triangles;
    for (const Obstacle& o : scene.obstacles)
      obstacle_triangles.push_back(detail::triangulate({o.vertices, {}}));
    const auto hits = detail::penetrations_at(scene, body_triangles, obstacle_triangles,
                                              identity_rotation(), scene.reference);
    if (hits.empty()) return scene;
    for (const Penetration& p : hits) {
      const std::size_t i = std::stoul(p.element.substr(p.element.find('[') + 1));
      const Rational grow(11, 10);
      if (p.element.rfind("robots", 0) == 0) {
        Robot& r = scene.robots[i];
        if (r.center == Point2{0, 0}) {
          r.radius /= 2;  // the robot in the hole: make it smaller
        } else {
          r.center = Point2{scene.reference.x + grow * (r.center.x - scene.reference.x),
                            scene.reference.y + grow * (r.center.y - scene.reference.y)};
        }
      } else {
        for (Point2& v : scene.obstacles[i].vertices) {
          v = Point2{scene.reference.x + grow * (v.x - scene.reference.x),
                     scene.reference.y + grow * (v.y - scene.reference.y)};
        }
      }
    }
  }
  throw std::logic_error("generate_scene: could not place the robots clear of the object");
}

}  // namespace

const std::vector<std::string>& generator_families() {
  static const std::vector<std::string> families{"ring",  "star",      "nonconvex", "holed",
                                                 "mixed", "obstacles", "thin"};
  return families;
}

Scene generate_scene(const std::string& family, std::uint64_t seed, std::uint64_t index) {
  const auto& families = generator_families();
  const auto f = std::find(families.begin(), families.end(), family);
  if (f == families.end()) throw std::invalid_argument("unknown scene family '" + family + "'");
  Stream rng(seed, index, static_cast<std::uint64_t>(f - families.begin()));
  Scene scene;
  scene.name = family + " seed " + std::to_string(seed) + " #" + std::to_string(index);
  if (family == "thin") return vetted(thin_scene(rng, std::move(scene)));
  Shape shape = family == "star"        ? star_shape(rng)
                : family == "nonconvex" ? nonconvex_shape(rng)
                                        : convex_shape(rng);
  // A holed object needs room for its hole about the origin: redraw thin convex shapes.
  while (family == "holed" && inradius(shape) < 0.4) shape = convex_shape(rng);
  const double scale = rng.uniform(0.8, 1.5);
  for (auto& [x, y] : shape) {
    x *= scale;
    y *= scale;
  }
  scene.object.outer = to_ring(shape);
  if (family == "holed") {
    const double h = rng.uniform(0.5, 0.85) * inradius(shape);  // shape already scaled
    const int k = rng.integer(3, 6);
    Shape hole;
    for (int i = 0; i < k; ++i)
      hole.emplace_back(h * std::cos(2 * M_PI * i / k), h * std::sin(2 * M_PI * i / k));
    scene.object.holes.push_back(geom::oriented(to_ring(hole), false));
  }
  scene.reference = geom::area_centroid(scene.object);
  const auto [width, radius] = width_and_radius(shape);
  const int n = family == "obstacles" ? rng.integer(2, 5) : rng.integer(3, 12);
  add_ring(scene, rng, n, width, radius, family == "mixed");
  if (family == "holed" && rng.uniform(0, 1) < 0.5) {
    // A small robot in the hole: it alone may hold the object when the ring is open.
    scene.robots.push_back(Robot{Point2{0, 0}, exact4(0.15 * scale)});  // the hole's centre
  }
  if (family == "obstacles") {
    const int walls = rng.integer(1, 2);
    for (int w = 0; w < walls; ++w) {
      const double a = rng.uniform(0, 2 * M_PI);
      const double d = radius + rng.uniform(0.1, 0.6);
      const double len = rng.uniform(1.0, 3.0), thick = rng.uniform(0.1, 0.3);
      const double cx = d * std::cos(a), cy = d * std::sin(a), ux = -std::sin(a), uy = std::cos(a);
      const double nx = std::cos(a), ny = std::sin(a);
      Shape wall{{cx - ux * len / 2, cy - uy * len / 2},
                 {cx + ux * len / 2, cy + uy * len / 2},
                 {cx + ux * len / 2 + nx * thick, cy + uy * len / 2 + ny * thick},
                 {cx - ux * len / 2 + nx * thick, cy - uy * len / 2 + ny * thick}};
      scene.obstacles.push_back(Obstacle{to_ring(wall)});
    }
  }
  return vetted(std::move(scene));
}

Scene hexagon_ring_scene(int robots, double gap_ratio) {
  auto exact6 = [](double v) {
    Rational r(mpz_class(std::to_string(std::llround(v * 1e6))), mpz_class(1000000));
    r.canonicalize();
    return r;
  };
  Scene s;
  for (int k = 0; k < 6; ++k)
    s.object.outer.push_back(
        Point2{exact6(std::cos(M_PI / 3 * k)), exact6(std::sin(M_PI / 3 * k))});
  s.reference = Point2{0, 0};
  s.reference_given = true;
  const double ring =
      std::max((gap_ratio * std::sqrt(3.0) + 1.0) / (2 * std::sin(M_PI / robots)), 1.51);
  for (int k = 0; k < robots; ++k) {
    const double a = 2 * M_PI * k / robots + 0.05;
    s.robots.push_back(
        Robot{Point2{exact6(ring * std::cos(a)), exact6(ring * std::sin(a))}, Rational(1, 2)});
  }
  s.name = "hexagon in " + std::to_string(robots) + " robots, gap/width " + number_text(gap_ratio);
  return s;
}

namespace {

// Exact text of a rational: a decimal when its expansion is finite, else "p/q" (quoted).
std::string exact_text(const Rational& v) {
  mpz_class den = v.get_den();
  int twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) {
    den /= 2;
    ++twos;
  }
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) {
    den /= 5;
    ++fives;
  }
  if (den != 1) {
    std::string quoted = "\"";  // appended, not concatenated: GCC 12 warns falsely on the latter
    quoted += v.get_str();
    quoted += '"';
    return quoted;
  }
  const int digits = std::max(twos, fives);
  if (digits == 0) return v.get_num().get_str();
  mpz_class p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(digits));
  const mpz_class scaled = v.get_num() * (p10 / v.get_den());
  mpz_class a = abs(scaled);
  std::string s = a.get_str();
  if (s.size() <= static_cast<std::size_t>(digits)) s.insert(s.begin(), digits - s.size() + 1, '0');
  s.insert(s.end() - digits, '.');
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (scaled < 0) s.insert(s.begin(), '-');
  return s;
}

std::string point_text(const Point2& p) {
  std::string s = "[";
  s += exact_text(p.x);
  s += ", ";
  s += exact_text(p.y);
  s += "]";
  return s;
}

std::string ring_text(const Ring& r) {
  std::string s = "[";
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i) s += ", ";
    s += point_text(r[i]);
  }
  s += "]";
  return s;
}

}  // namespace

std::string scene_to_yaml(const Scene& scene) {
  std::ostringstream out;
  out << "version: 1\n";
  if (!scene.name.empty()) {
    // Double-quoted YAML: backslashes and quotes escaped, so any name reads back as written.
    out << "name: \"";
    for (const char c : scene.name) {
      if (c == '"' || c == '\\') out << '\\';
      out << c;
    }
    out << "\"\n";
  }
  if (!scene.expected_verdict.empty())
    out << "expected_verdict: " << scene.expected_verdict << "\n";
  out << "object:\n  vertices: " << ring_text(scene.object.outer) << "\n";
  if (!scene.object.holes.empty()) {
    out << "  holes:\n";
    for (const Ring& h : scene.object.holes) out << "    - " << ring_text(h) << "\n";
  }
  out << "  reference: " << point_text(scene.reference) << "\n";
  if (scene.center_of_mass)
    out << "  center_of_mass: " << point_text(*scene.center_of_mass) << "\n";
  out << "robots:" << (scene.robots.empty() ? " []" : "") << "\n";
  for (const Robot& r : scene.robots)
    out << "  - {center: " << point_text(r.center) << ", radius: " << exact_text(r.radius) << "}\n";
  if (!scene.obstacles.empty()) {
    out << "obstacles:\n";
    for (const Obstacle& o : scene.obstacles)
      out << "  - vertices: " << ring_text(o.vertices) << "\n";
  }
  if (scene.threshold) out << "threshold: " << exact_text(*scene.threshold) << "\n";
  return out.str();
}

}  // namespace cagecheck
