// The object's exact rotational symmetry about its reference point (docs/theory.md, "Symmetric
// objects"): placements whose orientations differ by the symmetry's turn are the same set, so
// the free space repeats with that period and the arcs need cover only one period.
#pragma once

#include <cagecheck/geometry/polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>

namespace cagecheck::detail {

/// The largest k of 4, 2, 1 such that the object turned by 2 pi / k about `centre` is the object
/// itself, exactly: every ring turned is a ring of the object with its vertices shifted
/// cyclically. Only half and quarter turns are exact rational rotations, so those are the only
/// symmetries looked for; a vertex that breaks the symmetry only on paper (a collinear extra
/// one) gives 1, which is always sound.
int symmetry_order(const PolygonWithHoles& object, const Point2& centre);

/// `r` followed by `turns` turns of 2 pi / k (k = 1, 2 or 4; `turns` of either sign): the
/// rotation exactly, its angle bounds shifted outwards.
ExactRotation turned_by_symmetry(const ExactRotation& r, int k, long turns);

}  // namespace cagecheck::detail
