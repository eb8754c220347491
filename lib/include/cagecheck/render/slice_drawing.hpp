// The geometry of one slice, for pictures (docs/rendering.md). Computed from the same exact
// arrangement of C-obstacle boundaries that `slice` and `verify` build (docs/theory.md,
// "Configuration space and slices"), then converted to doubles: drawing coordinates never decide
// anything.
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/slice/free_slice.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace cagecheck {

/// A point for drawing only.
struct DrawPoint {
  double x = 0.0;
  double y = 0.0;
};
/// A closed cycle; a face is a list of cycles (outer counter-clockwise, holes clockwise), filled
/// with the even-odd rule.
using DrawCycle = std::vector<DrawPoint>;
using DrawFace = std::vector<DrawCycle>;
using DrawSegment = std::pair<DrawPoint, DrawPoint>;

/// One slice as drawn: the outer bound's arrangement (robots as inscribed polygons with
/// `disc_vertices` corners, so the C-obstacles drawn lie inside the exact ones by at most
/// r (1 - cos(pi / disc_vertices))), labelled with what the exact slice report proves.
struct SliceDrawing {
  int disc_vertices = 0;
  std::vector<DrawFace> covered_faces;  ///< faces inside some C-obstacle
  std::vector<DrawFace> start_faces;    ///< bounded free faces of the reference point's component
  /// The start's component holds the unbounded face, which extends beyond any picture;
  /// `unbounded_holes` are that face's holes (the outlines of the C-obstacle clusters).
  bool start_unbounded = false;
  std::vector<DrawCycle> unbounded_holes;
  std::vector<DrawSegment>
      start_slits;                    ///< free edges of the start's component between C-obstacles
  std::vector<DrawSegment> boundary;  ///< boundary of the union of the C-obstacles
  /// A vertex of the start's component farthest from the start (bounded components).
  std::optional<DrawPoint> farthest;
  SliceReport report;  ///< the exact slice at this rotation (its Knowledge fields are proofs)
};

/// Draws the slice at `rotation`. `disc_vertices` >= 4.
SliceDrawing draw_slice(const Scene& scene, const ExactRotation& rotation, int disc_vertices);

}  // namespace cagecheck
