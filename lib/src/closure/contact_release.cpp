#include "closure/contact_release.hpp"

#include "closure/float_model.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck::detail {
namespace {

// The point of the object's boundary (body frame at theta = 0) nearest p.
Vec closest_on_object(const FloatModel& m, Vec p) {
  Vec best{};
  double distance = HUGE_VAL;
  for (const auto& ring : m.rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec q = closest_on_segment(p, ring[i], ring[(i + 1) % ring.size()]);
      if (norm(p - q) < distance) {
        distance = norm(p - q);
        best = q;
      }
    }
  }
  return best;
}

Vec unit(Vec v) {
  const double n = norm(v);
  return n > 0 ? (1 / n) * v : Vec{};
}

}  // namespace

std::vector<Vec2> release_directions(const Scene& scene, double near) {
  const FloatModel m = float_model_of(scene);
  // Contact normals, from the object towards what it touches.
  std::vector<Vec> normals;
  for (std::size_t i = 0; i < m.centres.size(); ++i) {
    const Vec c = m.centres[i];
    if (m.inside_object(c) || m.distance_to_object(c) - m.radii[i] > near) continue;
    normals.push_back(unit(c - closest_on_object(m, c)));
  }
  for (const auto& obstacle : m.obstacles) {
    for (std::size_t j = 0; j < obstacle.size(); ++j) {
      const Vec q = obstacle[j];
      if (!m.inside_object(q) && m.distance_to_object(q) <= near)
        normals.push_back(unit(q - closest_on_object(m, q)));
      for (const auto& ring : m.rings) {
        for (const Vec& a : ring) {
          const Vec y = closest_on_segment(a, q, obstacle[(j + 1) % obstacle.size()]);
          if (norm(y - a) <= near && norm(y - a) > 0) normals.push_back(unit(y - a));
        }
      }
    }
  }
  normals.erase(std::remove_if(normals.begin(), normals.end(), [](Vec n) { return norm(n) == 0; }),
                normals.end());
  constexpr int kSpread = 72;
  std::vector<Vec> candidates;
  for (int k = 0; k < kSpread; ++k)
    candidates.push_back(Vec{std::cos(2 * M_PI * k / kSpread), std::sin(2 * M_PI * k / kSpread)});
  if (normals.empty()) return candidates;
  Vec away{};
  for (const Vec& n : normals) {
    away = away - n;
    candidates.push_back(-1 * n);
  }
  if (norm(away) > 0) candidates.push_back(unit(away));
  // How well v separates: the least of -n . v over the contacts (positive: away from all).
  auto score = [&](Vec v) {
    double s = HUGE_VAL;
    for (const Vec& n : normals) s = std::min(s, -dot(n, v));
    return s;
  };
  candidates.erase(
      std::remove_if(candidates.begin(), candidates.end(), [&](Vec v) { return score(v) <= 0; }),
      candidates.end());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](Vec a, Vec b) { return score(a) > score(b); });
  return candidates;
}

}  // namespace cagecheck::detail
