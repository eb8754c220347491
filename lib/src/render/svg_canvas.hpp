// A panel of an SVG picture: maps a box of world (or configuration-space) coordinates, y up, onto
// a square of pixels, y down, and writes the elements the pictures need. Doubles only: pictures
// never decide anything.
#pragma once

#include <cagecheck/render/slice_drawing.hpp>

#include <string>
#include <vector>

namespace cagecheck::detail {

/// An axis-parallel box, grown by points.
struct DrawBox {
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  void add(const DrawPoint& p);
  void add_disc(const DrawPoint& c, double r);
  bool empty() const { return xmin > xmax; }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  /// The smallest square box holding this one and a margin of `fraction` of its size.
  DrawBox squared(double fraction) const;
};

/// A number for SVG attributes: two decimals, no trailing zeros.
std::string svg_number(double v);
/// A figure for captions and tables: four significant digits ("0.2266").
std::string short_number(double v);
/// Text content with &, <, > and quotes escaped.
std::string xml_escaped(const std::string& text);

class SvgPanel {
 public:
  /// `box` (already square) drawn into the pixel square at (left, top) of side `side`.
  SvgPanel(const DrawBox& box, double left, double top, double side);

  DrawPoint pixel(const DrawPoint& world) const;
  double pixels(double world_length) const { return world_length * scale_; }
  const DrawBox& box() const { return box_; }

  /// Path data of cycles (M ... Z per cycle), for fill-rule evenodd.
  std::string path_data(const std::vector<DrawCycle>& cycles) const;
  /// Path data of the panel's rectangle followed by `holes` (the unbounded face's fill).
  std::string outside_path_data(const std::vector<DrawCycle>& holes) const;
  /// Path data of separate segments (M a L b per segment).
  std::string segments_data(const std::vector<DrawSegment>& segments) const;

  std::string circle(const DrawPoint& centre, double radius, const std::string& attributes) const;
  std::string cross(const DrawPoint& at, double size_pixels, const std::string& attributes) const;
  /// The panel's clip path (id) and frame.
  std::string clip_definition(const std::string& id) const;
  std::string frame() const;
  /// A bar of a round length (1, 2 or 5 times a power of ten) near a fifth of the panel width,
  /// in the lower left corner, labelled with its length.
  std::string scale_bar() const;

 private:
  DrawBox box_;
  double left_, top_, side_, scale_;
};

}  // namespace cagecheck::detail
