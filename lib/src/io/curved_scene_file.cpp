// Reading a scene with curved outlines (docs/scene-format.md, "Curved outlines"): the reader's
// curves, flattened once at the default tolerance for the polygons a curved scene shows and for
// its default reference point.
#include <cagecheck/io/scene_file.hpp>

#include "geometry/ring_geometry.hpp"
#include "io/scene_node.hpp"
#include "io/text_file.hpp"

namespace cagecheck {

CurvedScene load_curved_scene_file(const std::string& path) {
  return parse_curved_scene_text(detail::read_text_file(path, "scene"), path);
}

CurvedScene parse_curved_scene_text(const std::string& text, const std::string& source_name) {
  CurvedScene curved = detail::parse_curved_scene(text, source_name);
  if (!curved.has_curves()) return curved;
  auto flat = flatten(curved, default_flatten_tolerance(curved));
  if (auto* p = std::get_if<FlattenProblem>(&flat)) {
    const auto place = detail::scene_element_place_in(text, p->element);
    throw SceneError(source_name, place ? place->first : 0, place ? place->second : 0, p->element,
                     p->message);
  }
  const Scene& outer = std::get<FlattenedScene>(flat).outer;
  curved.scene.object = outer.object;
  curved.scene.obstacles = outer.obstacles;
  if (!curved.scene.reference_given) curved.scene.reference = geom::area_centroid(outer.object);
  return curved;
}

}  // namespace cagecheck
