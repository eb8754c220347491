// SVG path data (the `d` attribute: M, L, H, V, C, S, Q, T, A, Z, absolute and relative) read
// exactly into a curved region (docs/scene-format.md, "Curved outlines").
#pragma once

#include <cagecheck/geometry/curved_region.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

namespace cagecheck {

/// Where path data cannot be read: the character offset (0-based) and a sentence.
struct SvgPathProblem {
  std::size_t offset = 0;
  std::string message;
};

/// Each subpath becomes one closed curve (an open one is closed by a straight segment, as SVG's
/// fill closes it); numbers are read exactly (`0.1` is 1/10), arcs kept in SVG's endpoint form.
std::variant<CurvedRegion, SvgPathProblem> parse_svg_path(std::string_view text);

/// Path data for a region, exact (absolute commands; `H` and `V` for axis-parallel lines; numbers
/// in decimal where they have a finite decimal form, else as fractions `p/q`, which
/// parse_svg_path reads and SVG does not): parse_svg_path gives the region back.
std::string svg_path_text(const CurvedRegion& region);

}  // namespace cagecheck
