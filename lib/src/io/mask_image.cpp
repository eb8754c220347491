// PNG masks through libpng's simplified API (libpng 1.6: png_image), the reference PNG library
// that Debian ships and every image tool links; 8-bit gray and alpha suffices for a mask.
#include <cagecheck/io/mask_image.hpp>

#include <png.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace cagecheck {

std::variant<PixelMask, std::string> read_png_mask(const std::string& path, MaskPolarity polarity) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    const std::string message = image.message;
    png_image_free(&image);
    return "cannot read " + path + " as a PNG image: " + message;
  }
  image.format = PNG_FORMAT_GA;  // gray and alpha, a byte each
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    const std::string message = image.message;
    png_image_free(&image);
    return "cannot read " + path + " as a PNG image: " + message;
  }
  PixelMask mask{image.width, image.height,
                 std::vector<bool>(std::size_t{image.width} * image.height)};
  bool transparent = false;
  for (std::size_t i = 0; i < mask.set.size(); ++i)
    transparent = transparent || pixels[2 * i + 1] < 128;
  for (std::size_t i = 0; i < mask.set.size(); ++i) {
    const bool opaque = pixels[2 * i + 1] >= 128;
    const bool light = pixels[2 * i] >= 128;
    mask.set[i] = transparent ? opaque : (polarity == MaskPolarity::light_object) == light;
  }
  png_image_free(&image);
  return mask;
}

std::variant<ImportedScene, PixelRegionProblem> mask_scene(const PixelMask& mask,
                                                           const Rational& pixel_size) {
  auto region = pixel_region(mask, pixel_size);
  if (auto* p = std::get_if<PixelRegionProblem>(&region)) return *p;
  ImportedScene scene;
  scene.object = std::get<CurvedRegion>(region);
  scene.flatten_tolerance = 2 * pixel_size;
  scene.notes.push_back("the object is the union of the mask's " +
                        std::to_string(std::count(mask.set.begin(), mask.set.end(), true)) +
                        " object pixels, each " + to_exact_text(pixel_size) +
                        " wide, the image's top-left corner at the origin, y up");
  scene.notes.push_back(
      "flatten_tolerance is two pixels: the outline is known to a pixel, and a straight chord "
      "across a staircase passes its corners 0.7 pixel away");
  scene.notes.push_back("add the robots under 'robots:'");
  return scene;
}

}  // namespace cagecheck
