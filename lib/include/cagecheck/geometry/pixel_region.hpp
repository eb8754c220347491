// The union of a binary mask's pixels as a region bounded by straight segments, exactly
// (docs/scene-format.md, "Masks"): a segmentation mask of an object becomes a curved outline
// whose inner and outer polygons the flattening simplifies (docs/theory.md, "Straight runs").
#pragma once

#include <cagecheck/geometry/curved_region.hpp>

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

namespace cagecheck {

/// A binary image, row 0 at the top: `set[row * width + column]` says the pixel is the object's.
struct PixelMask {
  std::size_t width = 0;
  std::size_t height = 0;
  std::vector<bool> set;

  bool at(std::size_t column, std::size_t row) const { return set[row * width + column]; }
};

/// Why a mask is not one object: where (a pixel) and why.
struct PixelRegionProblem {
  std::size_t column = 0;
  std::size_t row = 0;
  std::string message;
};

/// The union of the set pixels, pixel (c, r) being the closed square
/// [c s, (c + 1) s] x [-(r + 1) s, -r s] for the pixel size s (the image's top row highest,
/// y up): its outline and holes as closed curves of straight segments, corners only. Refused:
/// an empty mask, pixels that meet only at a corner (the union pinches to a point there), and
/// more than one separate part (the object is one body with holes).
std::variant<CurvedRegion, PixelRegionProblem> pixel_region(const PixelMask& mask,
                                                            const Rational& pixel_size);

}  // namespace cagecheck
