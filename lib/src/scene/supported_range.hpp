// The range of numbers cagecheck supports (issue 18, docs/scene-format.md "Supported range").
// Exact arithmetic has no range, but the filters, plans and pictures carry doubles, whose
// products overflow around 1e308 (CGAL's sweep crashed from coordinates of 1e103): every number
// stays far inside, and, measured in the object's own units (where the verifier works), so does
// the scene. Checked when a scene is read (with the file position) and again by verify.
#pragma once

#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <string>

namespace cagecheck::detail {

/// The object's extent about its reference point: the largest coordinate difference of an outer
/// vertex from it (the unit of the supported range and of verify's own frame).
Rational object_extent(const Scene& scene);

/// Why a number is outside the supported magnitudes (nonzero ones within [1e-30, 1e30]).
std::optional<std::string> magnitude_problem(const Rational& value);

/// Why a robot is outside the supported range about the reference point `p0`, the object's
/// extent about it being `extent`: its centre's coordinates off p0 plus its radius within
/// 1e12 extents, its radius at least 1e-12 extents.
std::optional<std::string> robot_range_problem(const Robot& robot, const Point2& p0,
                                               const Rational& extent);

/// Why an obstacle vertex is outside the supported range (coordinates off p0 within 1e12
/// extents).
std::optional<std::string> vertex_range_problem(const Point2& vertex, const Point2& p0,
                                                const Rational& extent);

/// The first problem of a whole scene, with the element's path (`robots[2].center[0]: ...`);
/// empty when it is within the supported range.
std::string range_problem(const Scene& scene);

}  // namespace cagecheck::detail
