#include "closure/inner_start.hpp"

#include "closure/contact_release.hpp"

#include <cmath>

namespace cagecheck::detail {

// The inner start slice covers p0 when the object touches (or nearly touches) a robot or
// obstacle at its pose (its robots are grown, its obstacles dilated), and no escape could be
// proven. A short translation away from the contacts, planned in floating point, is checked
// exactly (the validator's translation test from the file's pose) and its end must be free in
// the inner start slice. Steps from rho/8 down to rho 2^-30, the longest that works: the farther
// from the contact, the coarser the polygons that still free it.
KPoint InnerStart::at(ArcSlices& slices, LazyWitnessValidator& validator) {
  if (found_for_vertices_ == slices.disc_vertices()) return found_;
  found_for_vertices_ = slices.disc_vertices();
  found_ = start_;
  release_.reset();
  const CoverArrangement& start = slices.slice(0, ArcModel::Inner).arrangement;
  if (start.component_at(start_)) return found_;
  const double rho = to_double(rho_);
  const double near = 0.02 * slices.max_radius() + 1e-9 * (1 + rho);
  const std::vector<Vec2> directions = release_directions(scene_, near);
  constexpr std::size_t kDirections = 12;
  for (std::size_t d = 0; d < directions.size() && d < kDirections; ++d) {
    for (int k = 3; k <= 30; ++k) {
      deadline_.check();
      const double step = std::ldexp(rho, -k);
      const Point2 p1{scene_.reference.x + Rational(step * directions[d].x),
                      scene_.reference.y + Rational(step * directions[d].y)};
      if (!start.component_at(to_kernel(p1))) continue;
      if (!validator.get().translation_clear(identity_rotation(), scene_.reference, p1)) continue;
      release_ = p1;
      found_ = to_kernel(p1);
      return found_;
    }
  }
  return found_;
}

}  // namespace cagecheck::detail
