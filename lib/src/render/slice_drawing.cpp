// Slice geometry for pictures: the outer bound's arrangement at one exact rotation, read out as
// faces, slits and boundary in doubles (drawing only; docs/theory.md, "Exactness" keeps doubles out
// of decisions, and nothing here feeds back into a verdict).
#include <cagecheck/render/slice_drawing.hpp>

#include "slice/free_slice_outer.hpp"

#include <stdexcept>

namespace cagecheck {
namespace {

using namespace detail;

DrawPoint drawn(const KPoint& p) {
  return DrawPoint{CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

DrawFace drawn(const std::vector<std::vector<KPoint>>& cycles) {
  DrawFace face;
  for (const auto& cycle : cycles) {
    DrawCycle c;
    c.reserve(cycle.size());
    for (const KPoint& p : cycle) c.push_back(drawn(p));
    face.push_back(std::move(c));
  }
  return face;
}

}  // namespace

SliceDrawing draw_slice(const Scene& scene, const ExactRotation& rotation, int disc_vertices) {
  if (disc_vertices < 4)
    throw std::invalid_argument("draw_slice: disc_vertices must be at least 4");
  SliceDrawing out;
  out.disc_vertices = disc_vertices;
  // The exact knowledge at this rotation, at the same polygon resolution (no refinement: the
  // picture shows this resolution and the labels say what it proves).
  // The outer bound's arrangement is the one drawn: kept from the slice computation, not rebuilt.
  SliceWithArrangement slice =
      compute_slice_keeping_outer(scene, rotation, SliceOptions{disc_vertices, disc_vertices});
  out.report = std::move(slice.report);
  const CoverArrangement& arrangement = slice.outer;
  const KPoint start = to_kernel(scene.reference);
  const std::optional<std::size_t> located =
      out.report.penetrating() ? std::nullopt : arrangement.component_at(start);
  const bool start_free = located.has_value();
  const std::size_t start_id = located.value_or(0);

  for (const ArrangementFace& face : arrangement.faces_of_layer0()) {
    if (face.covered) {
      out.covered_faces.push_back(drawn(face.cycles));
    } else if (start_free && face.component == start_id) {
      if (face.unbounded) {
        out.start_unbounded = true;
        out.unbounded_holes = drawn(face.cycles);
      } else {
        out.start_faces.push_back(drawn(face.cycles));
      }
    }
  }
  if (start_free) {
    for (const FreeSlit& slit : arrangement.free_slits_of_layer0()) {
      if (slit.component == start_id)
        out.start_slits.push_back({drawn(slit.source), drawn(slit.target)});
    }
    if (!out.start_unbounded) out.farthest = drawn(arrangement.farthest_vertex(start_id, start));
  }
  for (const BoundarySegment& s : arrangement.union_boundary())
    out.boundary.push_back({drawn(s.source), drawn(s.target)});
  return out;
}

}  // namespace cagecheck
