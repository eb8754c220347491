// An SVG drawing read as a scene (docs/cli.md, "import"): the object is the filled shape with id
// `object` (else the largest), the other filled shapes are obstacles, `<circle>` elements are
// robots, and a `<circle id="reference">` marks the reference point. Everything is exact: the
// drawing's numbers are read from their text, transforms are rational maps.
#pragma once

#include <cagecheck/io/imported_scene.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cagecheck {

/// How drawing units become scene units.
struct SvgImportOptions {
  /// Scene units per drawing unit, after `units` (exact).
  Rational scale{1};
  /// A physical unit (`m`, `cm`, `mm`, `in`) to convert to, from the root's `width` and
  /// `viewBox`; empty: the drawing's user units.
  std::string units;
  /// Keep SVG's y axis pointing down (default: mirrored so the drawing reads upright, y up).
  bool y_down = false;
};

/// Where a drawing cannot be read: line and column (1-based) of the element, what it is
/// (`path#hole`, `text`), and a sentence.
struct SvgDrawingProblem {
  std::size_t line = 0;
  std::size_t column = 0;
  std::string element;
  std::string message;
};

/// The scene of an SVG document's text.
std::variant<ImportedScene, SvgDrawingProblem> read_svg_drawing(std::string_view text,
                                                                const SvgImportOptions& options);

}  // namespace cagecheck
