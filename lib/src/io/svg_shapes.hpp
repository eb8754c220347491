// SVG's basic shapes as exact curved regions, and the style properties that decide whether
// and how a shape is filled (docs/cli.md, "import").
#pragma once

#include <cagecheck/geometry/curved_region.hpp>

#include <pugixml.hpp>

#include <optional>
#include <string>
#include <variant>

namespace cagecheck::detail {

/// A property as it applies to the element: its `style` declaration, else its attribute, else
/// the nearest ancestor's (for inherited properties), else empty.
std::string style_property(const pugi::xml_node& node, const std::string& name, bool inherited);

/// The region a `path`, `rect`, `ellipse`, `polygon` or `polyline` element fills, in its own
/// coordinates, or why it cannot be read.
std::variant<CurvedRegion, std::string> shape_region(const pugi::xml_node& node);

/// An attribute read as an exact number (absent: `fallback`; empty when neither).
std::variant<Rational, std::string> number_attribute(const pugi::xml_node& node, const char* name,
                                                     std::optional<Rational> fallback);

}  // namespace cagecheck::detail
