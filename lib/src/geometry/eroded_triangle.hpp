// The outer model's eroded obstacles (docs/theory.md, "Eroded obstacles"):
// every set the outer model uses must lie inside the real obstacle.
#pragma once

#include <cagecheck/geometry/polygon.hpp>

#include <optional>

namespace cagecheck::detail {

/// Triangle `t` (counter-clockwise) eroded by at least `epsilon` >= 0: a triangle inside
/// {x : the disc of radius epsilon about x lies in t}, or nothing when that set is empty or too
/// thin to certify (epsilon at or above the inradius). `epsilon = 0` gives `t` itself.
std::optional<Ring> eroded_triangle(const Ring& t, const Rational& epsilon);

}  // namespace cagecheck::detail
