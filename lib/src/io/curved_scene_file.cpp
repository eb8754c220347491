// Reading a scene with curved outlines (docs/scene-format.md, "Curved outlines"): the reader's
// curves, flattened once at the default tolerance for the polygons a curved scene shows and for
// its default reference point.
#include <cagecheck/io/scene_file.hpp>

#include "geometry/ring_geometry.hpp"
#include "io/scene_node.hpp"
#include "io/text_file.hpp"

namespace cagecheck {

CurvedScene load_curved_scene_file(const std::string& path) {
  CurvedScene curved = detail::parse_curved_scene(detail::read_text_file(path, "scene"), path);
  if (!curved.has_curves()) return curved;
  auto flat = flatten(curved, default_flatten_tolerance(curved));
  if (auto* p = std::get_if<FlattenProblem>(&flat)) {
    const auto place = scene_element_place(path, p->element);
    throw SceneError(path, place ? place->first : 0, place ? place->second : 0, p->element,
                     p->message);
  }
  const Scene& outer = std::get<FlattenedScene>(flat).outer;
  curved.scene.object = outer.object;
  curved.scene.obstacles = outer.obstacles;
  if (!curved.scene.reference_given) curved.scene.reference = geom::area_centroid(outer.object);
  return curved;
}

}  // namespace cagecheck
