#include "scene/supported_range.hpp"

#include <cmath>
#include <cstdio>

namespace cagecheck::detail {
namespace {

Rational power_of_ten(long exponent) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  return exponent < 0 ? Rational(mpz_class(1), p) : Rational(p);
}

const Rational& largest_magnitude() {
  static const Rational v = power_of_ten(30);
  return v;
}
const Rational& smallest_magnitude() {
  static const Rational v = power_of_ten(-30);
  return v;
}
const Rational& widest_ratio() {
  static const Rational v = power_of_ten(12);
  return v;
}
const Rational& smallest_ratio() {
  static const Rational v = power_of_ten(-12);
  return v;
}

Rational off(const Point2& p, const Point2& p0) {
  return std::max(abs(p.x - p0.x), abs(p.y - p0.y));
}

std::string approx(const Rational& v) {
  char text[48];
  const double d = v.get_d();
  if (v != 0 && (!std::isfinite(d) || d == 0)) {
    // Beyond a double: the power of ten from the digits of numerator and denominator.
    const long digits = static_cast<long>(mpz_sizeinbase(v.get_num_mpz_t(), 10)) -
                        static_cast<long>(mpz_sizeinbase(v.get_den_mpz_t(), 10));
    std::snprintf(text, sizeof text, "%sabout 1e%ld", v < 0 ? "-" : "", digits);
    return text;
  }
  std::snprintf(text, sizeof text, "%.3g", d);
  return text;
}

}  // namespace

Rational object_extent(const Scene& scene) {
  Rational extent = 0;
  for (const Point2& p : scene.object.outer) {
    extent = std::max(
        {extent, Rational(abs(p.x - scene.reference.x)), Rational(abs(p.y - scene.reference.y))});
  }
  return extent;
}

std::optional<std::string> magnitude_problem(const Rational& value) {
  const Rational a = abs(value);
  if (a == 0 || (a >= smallest_magnitude() && a <= largest_magnitude())) return std::nullopt;
  return "the number " + approx(value) +
         " is outside the supported range: nonzero numbers must have a magnitude between 1e-30 and "
         "1e30";
}

std::optional<std::string> robot_range_problem(const Robot& robot, const Point2& p0,
                                               const Rational& extent) {
  if (off(robot.center, p0) + robot.radius > widest_ratio() * extent) {
    return "the robot lies " + approx((off(robot.center, p0) + robot.radius) / extent) +
           " times the object's extent from the reference point; the supported range is 1e12 times "
           "it";
  }
  if (robot.radius < smallest_ratio() * extent) {
    return "the radius is " + approx(robot.radius / extent) +
           " times the object's extent; the supported range starts at 1e-12 times it";
  }
  return std::nullopt;
}

std::optional<std::string> vertex_range_problem(const Point2& vertex, const Point2& p0,
                                                const Rational& extent) {
  if (off(vertex, p0) <= widest_ratio() * extent) return std::nullopt;
  return "the vertex lies " + approx(off(vertex, p0) / extent) +
         " times the object's extent from the reference point; the supported range is 1e12 times "
         "it";
}

std::string range_problem(const Scene& scene) {
  auto point = [](const Point2& p, const std::string& path) -> std::string {
    if (auto m = magnitude_problem(p.x)) return path + "[0]: " + *m;
    if (auto m = magnitude_problem(p.y)) return path + "[1]: " + *m;
    return {};
  };
  for (std::size_t i = 0; i < scene.object.outer.size(); ++i) {
    if (auto p = point(scene.object.outer[i], "object.vertices[" + std::to_string(i) + "]");
        !p.empty())
      return p;
  }
  for (std::size_t h = 0; h < scene.object.holes.size(); ++h) {
    for (std::size_t i = 0; i < scene.object.holes[h].size(); ++i) {
      const std::string path = "object.holes[" + std::to_string(h) + "][" + std::to_string(i) + "]";
      if (auto p = point(scene.object.holes[h][i], path); !p.empty()) return p;
    }
  }
  if (auto p = point(scene.reference, "object.reference"); !p.empty()) return p;
  if (scene.center_of_mass) {
    if (auto p = point(*scene.center_of_mass, "object.center_of_mass"); !p.empty()) return p;
  }
  const Rational extent = object_extent(scene);
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const std::string path = "robots[" + std::to_string(i) + "]";
    if (auto p = point(scene.robots[i].center, path + ".center"); !p.empty()) return p;
    if (auto m = magnitude_problem(scene.robots[i].radius)) return path + ".radius: " + *m;
    if (auto m = robot_range_problem(scene.robots[i], scene.reference, extent))
      return path + ": " + *m;
  }
  for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
    for (std::size_t i = 0; i < scene.obstacles[j].vertices.size(); ++i) {
      const std::string path =
          "obstacles[" + std::to_string(j) + "].vertices[" + std::to_string(i) + "]";
      if (auto p = point(scene.obstacles[j].vertices[i], path); !p.empty()) return p;
      if (auto m = vertex_range_problem(scene.obstacles[j].vertices[i], scene.reference, extent))
        return path + ": " + *m;
    }
  }
  if (scene.threshold) {
    if (auto m = magnitude_problem(*scene.threshold)) return "threshold: " + *m;
  }
  return {};
}

}  // namespace cagecheck::detail
