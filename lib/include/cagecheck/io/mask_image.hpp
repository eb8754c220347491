// A binary mask image (PNG) of an object, read as the union of its pixels (docs/cli.md,
// "import"): with an alpha channel that has transparent pixels, the opaque pixels are the
// object; otherwise the light ones (or the dark ones, when asked).
#pragma once

#include <cagecheck/geometry/pixel_region.hpp>
#include <cagecheck/io/imported_scene.hpp>

#include <string>
#include <variant>

namespace cagecheck {

/// Which pixels of an image without transparency are the object's.
enum class MaskPolarity { light_object, dark_object };

/// The mask of a PNG file, or why it cannot be read (libpng's message).
std::variant<PixelMask, std::string> read_png_mask(const std::string& path, MaskPolarity polarity);

/// The scene of a mask: the object is the union of its pixels, each `pixel_size` wide (exact),
/// with the image's top-left corner at the origin and y up; `flatten_tolerance` is two pixels
/// (the outline is known to a pixel, and chords across the staircase pass its corners 0.7
/// pixel away), so the flattening simplifies the staircase.
/// Refused as pixel_region refuses the mask (the pixel and why).
std::variant<ImportedScene, PixelRegionProblem> mask_scene(const PixelMask& mask,
                                                           const Rational& pixel_size);

}  // namespace cagecheck
