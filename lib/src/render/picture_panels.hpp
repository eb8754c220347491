// The pieces of every picture (docs/rendering.md): the world panel, the slice panel and the
// legend, shared by `render` (one SVG) and `report` (the HTML page). Doubles only.
#pragma once

#include "render/svg_canvas.hpp"

#include <cagecheck/render/slice_drawing.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <string>
#include <utility>
#include <vector>

namespace cagecheck::detail {

/// The world at the file's pose, in doubles.
struct WorldGeometry {
  std::vector<DrawCycle> object;  ///< outer ring, then holes
  DrawPoint reference;
  double rho = 0;  ///< the object's radius about its reference point
  std::vector<std::pair<DrawPoint, double>> robots;
  std::vector<DrawCycle> obstacles;
};
WorldGeometry world_geometry(const Scene& scene);

/// A square box holding the robots, obstacles, every orientation of the object at its start and,
/// when given, the object along the witness.
DrawBox world_box(const WorldGeometry& world, const EscapeWitness* witness);
/// A square box holding the slice's C-obstacles, its start component and the threshold circle
/// unless that is much larger than the rest (then it is left out and `threshold_shown` false).
DrawBox slice_box(const std::vector<const SliceDrawing*>& slices, const Scene& scene,
                  bool& threshold_shown);

/// A square box about the start's bounded free component (faces, slits and the start); empty
/// when the component is unbounded.
DrawBox start_component_box(const SliceDrawing& slice, const Scene& scene);

/// SVG `transform` placing the object (drawn at the file's pose) with its reference point at
/// `position` turned by `theta` radians.
std::string object_transform(const SvgPanel& panel, const WorldGeometry& world,
                             const DrawPoint& position, double theta);

/// Robots, obstacles and the reference point's start (no object).
std::string world_fixed_svg(const SvgPanel& panel, const WorldGeometry& world);
/// The object's path element, with the given transform (may be empty) and id (may be empty).
std::string object_svg(const SvgPanel& panel, const WorldGeometry& world,
                       const std::string& transform, const std::string& id);
/// The witness's reference-point path as a polyline.
std::string witness_path_svg(const SvgPanel& panel, const EscapeWitness& witness);

/// The slice's C-obstacles, start component (coloured by what the exact slice proves), slits,
/// farthest point, threshold circle and start, clipped to the panel (`clip_id` defined by the
/// caller with SvgPanel::clip_definition).
std::string slice_svg(const SvgPanel& panel, const SliceDrawing& slice, const Scene& scene,
                      bool threshold_shown, const std::string& clip_id);
/// A start component too small to see in `panel` (under 8% of its width) drawn again,
/// magnified, in a white square of `size` pixels at (x, y), with its zoom factor; empty when the
/// component is large enough or unbounded. `clip_id` must be unique in the document.
std::string start_inset_svg(const SvgPanel& panel, const SliceDrawing& slice, const Scene& scene,
                            bool threshold_shown, double x, double y, double size,
                            const std::string& clip_id);

/// One line saying what the slice proves, e.g. "bounded, stays within d" (for captions).
std::string slice_summary(const SliceDrawing& slice);

/// The legend of both panels, in rows starting at (left, top), `width` pixels wide; returns the
/// SVG and sets `height` to the pixels used.
std::string legend_svg(double left, double top, double width, double& height);

}  // namespace cagecheck::detail
