// A mask's pixel union traced into rings (docs/scene-format.md, "Masks"): every pixel side with
// an empty pixel (or the image's border) across it is a boundary edge, directed with the object on
// its left; each lattice point then starts at most one edge, except where two pixels meet only at
// a corner, and following the edges gives the rings.
#include <cagecheck/geometry/pixel_region.hpp>

#include "geometry/ring_geometry.hpp"

#include <map>
#include <utility>

namespace cagecheck {
namespace {

using Lattice = std::pair<long, long>;  // (x, y) in pixel units, y up: row r spans y in [-r-1, -r]

struct Edge {
  Lattice to;
  std::size_t column, row;  // the pixel the edge bounds
};

// The boundary edges, by their start; a second edge from the same start is a pinch.
std::variant<std::map<Lattice, Edge>, PixelRegionProblem> boundary_edges(const PixelMask& m) {
  std::map<Lattice, Edge> edges;
  const auto filled = [&](long c, long r) {
    return c >= 0 && r >= 0 && c < static_cast<long>(m.width) && r < static_cast<long>(m.height) &&
           m.at(static_cast<std::size_t>(c), static_cast<std::size_t>(r));
  };
  for (std::size_t row = 0; row < m.height; ++row) {
    for (std::size_t column = 0; column < m.width; ++column) {
      if (!m.at(column, row)) continue;
      const long c = static_cast<long>(column), r = static_cast<long>(row);
      const long top = -r, bottom = -r - 1;
      // Counter-clockwise about the pixel: bottom, right, top, left sides.
      const std::pair<Lattice, Lattice> sides[] = {{{c, bottom}, {c + 1, bottom}},
                                                   {{c + 1, bottom}, {c + 1, top}},
                                                   {{c + 1, top}, {c, top}},
                                                   {{c, top}, {c, bottom}}};
      const bool open[] = {!filled(c, r + 1), !filled(c + 1, r), !filled(c, r - 1),
                           !filled(c - 1, r)};
      for (int k = 0; k < 4; ++k) {
        if (!open[k]) continue;
        if (!edges.emplace(sides[k].first, Edge{sides[k].second, column, row}).second)
          return PixelRegionProblem{column, row,
                                    "pixels meet only at a corner here, so the object pinches "
                                    "to a point: fill or clear one of them"};
      }
    }
  }
  return edges;
}

}  // namespace

std::variant<CurvedRegion, PixelRegionProblem> pixel_region(const PixelMask& mask,
                                                            const Rational& pixel_size) {
  auto found = boundary_edges(mask);
  if (auto* p = std::get_if<PixelRegionProblem>(&found)) return *p;
  auto& edges = std::get<std::map<Lattice, Edge>>(found);
  if (edges.empty()) return PixelRegionProblem{0, 0, "the mask has no object pixels"};
  CurvedRegion region;
  std::vector<std::pair<std::size_t, std::size_t>> outlines;  // a pixel of each separate part
  while (!edges.empty()) {
    // Following edges from the least start: the lowest-leftmost corner of an outline or a hole.
    const Lattice first = edges.begin()->first;
    const Edge first_edge = edges.begin()->second;
    std::vector<Lattice> corners;
    Lattice at = first, previous_direction{0, 0};
    do {
      const Edge e = edges.at(at);
      edges.erase(at);
      const Lattice direction{e.to.first - at.first, e.to.second - at.second};
      if (direction != previous_direction) corners.push_back(at);  // a turn: keep the corner
      previous_direction = direction;
      at = e.to;
    } while (at != first);
    Ring ring;
    for (const Lattice& p : corners)
      ring.push_back(Point2{Rational(p.first) * pixel_size, Rational(p.second) * pixel_size});
    ring = geom::without_repeated_vertices(ring);
    // Object on the left: outlines run counter-clockwise, holes clockwise.
    if (geom::twice_signed_area(ring) > 0) outlines.emplace_back(first_edge.column, first_edge.row);
    ClosedCurve curve;
    for (std::size_t i = 0; i < ring.size(); ++i)
      curve.segments.push_back(CurveSegment{{ring[i], ring[(i + 1) % ring.size()]}});
    region.curves.push_back(std::move(curve));
  }
  if (outlines.size() > 1) {
    const auto [c, r] = outlines[1];
    return PixelRegionProblem{
        c, r,
        "the mask has " + std::to_string(outlines.size()) +
            " separate parts (another one at pixel column " + std::to_string(outlines[0].first) +
            ", row " + std::to_string(outlines[0].second) +
            "); the object is one piece (with holes): clear the parts that are not the object"};
  }
  return region;
}

}  // namespace cagecheck
