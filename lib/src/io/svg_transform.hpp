// SVG's transform attribute as an exact affine map, and curved regions moved by it
// (docs/cli.md, "import"): translate, scale, matrix and rotations by quarter turns are
// rational; an arc keeps SVG's endpoint form only under maps that keep its axes' directions
// rational (axis-parallel scaling, quarter turns, mirrors, or uniform scaling).
#pragma once

#include <cagecheck/geometry/curved_region.hpp>

#include <string>
#include <string_view>
#include <variant>

namespace cagecheck::detail {

/// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  Rational a{1}, b{0}, c{0}, d{1}, e{0}, f{0};

  Point2 apply(const Point2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  /// This map after `inner`: x -> this(inner(x)).
  Affine after(const Affine& inner) const;
};

/// A transform list (`translate(10 20) scale(2)`), or why it cannot be read exactly.
std::variant<Affine, std::string> parse_transform(std::string_view text);

/// The region moved by the map, or why an arc of it cannot be (the map must be invertible).
std::variant<CurvedRegion, std::string> transformed(const CurvedRegion& region, const Affine& map);

}  // namespace cagecheck::detail
