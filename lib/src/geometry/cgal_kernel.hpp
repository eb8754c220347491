// The exact kernel used by every verdict-deciding construction (docs/theory.md, "Exactness"), and
// the conversions between the library's Rational values and kernel numbers. Internal header.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <type_traits>
#include <vector>

namespace cagecheck::detail {

using Kernel = CGAL::Epeck;
using FT = Kernel::FT;
using KPoint = Kernel::Point_2;
using KVector = Kernel::Vector_2;

static_assert(std::is_same_v<FT::Exact_type, mpq_class>,
              "cagecheck expects CGAL's exact rational type to be GMP's mpq_class "
              "(define CGAL_USE_GMPXX)");

inline FT to_ft(const Rational& r) {
  return FT(r);
}
// A copy, never a reference: a lazy number's exact value may be a temporary that a reference
// would outlive.
inline Rational to_rational(const FT& x) {
  return Rational(x.exact());
}
inline KPoint to_kernel(const Point2& p) {
  return KPoint(to_ft(p.x), to_ft(p.y));
}
inline Point2 to_point(const KPoint& p) {
  return Point2{to_rational(p.x()), to_rational(p.y())};
}

inline std::vector<KPoint> to_kernel(const Ring& ring) {
  std::vector<KPoint> out;
  out.reserve(ring.size());
  for (const Point2& p : ring) out.push_back(to_kernel(p));
  return out;
}

}  // namespace cagecheck::detail
