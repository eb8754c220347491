// `cagecheck render`: the world beside one slice, as one SVG (docs/rendering.md).
#include <cagecheck/render/render_svg.hpp>

#include "render/picture_panels.hpp"

#include <cmath>
#include <cstdio>

namespace cagecheck {

using namespace detail;

namespace {

// The witness pose `options.highlight_pose`, outlined, with its label on the side with more room
// (left of it when it lies right of `middle`, the panel's middle in pixels).
std::string highlight_svg(const SvgPanel& panel, const WorldGeometry& world,
                          const EscapeWitness* witness, const PictureOptions& options,
                          double middle) {
  if (!witness || !options.highlight_pose || *options.highlight_pose >= witness->poses.size())
    return "";
  const WitnessPose& peak = witness->poses[*options.highlight_pose];
  const DrawPoint at{to_double(peak.position.x), to_double(peak.position.y)};
  std::string out = "<g class=\"highlight\" opacity=\"0.6\">" +
                    object_svg(panel, world, object_transform(panel, world, at, peak.theta),
                               options.id_prefix + "highlight-pose") +
                    "</g>\n";
  const DrawPoint label = panel.pixel(at);
  const bool left = label.x > middle;
  out += "<text x=\"" + svg_number(label.x + (left ? -8 : 8)) + "\" y=\"" +
         svg_number(label.y - 12) + "\" font-size=\"12\" fill=\"#b00\" text-anchor=\"" +
         (left ? "end" : "start") + "\">" + xml_escaped(options.highlight_label) + "</text>\n";
  return out;
}

// Robots as dashed circles, no fill (where the file puts them, beside a shrunk or moved copy).
std::string outlines_svg(const SvgPanel& panel, const std::vector<Robot>& robots) {
  std::string out;
  for (const Robot& r : robots) {
    out += panel.circle({to_double(r.center.x), to_double(r.center.y)}, to_double(r.radius),
                        "class=\"outline\" fill=\"none\" stroke=\"#1f3f73\" stroke-width=\"1\" "
                        "stroke-dasharray=\"4 3\"");
  }
  return out;
}

// The witness's path and its last pose, faded.
std::string witness_svg(const SvgPanel& panel, const WorldGeometry& world,
                        const EscapeWitness& witness) {
  const WitnessPose& last = witness.poses.back();
  return witness_path_svg(panel, witness) + "<g opacity=\"0.45\">" +
         object_svg(
             panel, world,
             object_transform(panel, world,
                              {to_double(last.position.x), to_double(last.position.y)}, last.theta),
             "") +
         "</g>\n";
}

}  // namespace

std::string render_svg(const Scene& scene, const ExactRotation& rotation,
                       const PictureOptions& options) {
  const SliceDrawing slice = draw_slice(scene, rotation, options.disc_vertices);
  const WorldGeometry world = world_geometry(scene);
  const double theta = rotation.angle_estimate();
  const EscapeWitness* witness = options.witness ? &*options.witness : nullptr;

  constexpr double margin = 16;
  const double side = options.panel_pixels;
  const double width = 2 * side + 3 * margin;
  const double header = 28 + 16 * options.caption.size() + 20;
  bool threshold_shown = false;
  const SvgPanel world_panel(world_box(world, witness), margin, header, side);
  const SvgPanel slice_panel(slice_box({&slice}, scene, threshold_shown), 2 * margin + side, header,
                             side);
  double legend_height = 0;
  const std::string legend =
      legend_svg(margin, header + side + 40, width - 2 * margin, legend_height);
  const double height = header + side + 40 + legend_height + margin;

  char angle[96];
  std::snprintf(angle, sizeof angle, "%.6g\xC2\xB0", theta * 180 / M_PI);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width) + "\" height=\"" +
         svg_number(height) + "\" viewBox=\"0 0 " + svg_number(width) + " " + svg_number(height) +
         "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  const std::string& id = options.id_prefix;
  out += "<defs>" + slice_panel.clip_definition(id + "slice-clip") +
         world_panel.clip_definition(id + "world-clip") + "</defs>\n";
  const std::string title = scene.name.empty() ? scene.source : scene.name;
  out += "<text x=\"" + svg_number(margin) + "\" y=\"22\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escaped(title) + "</text>\n";
  double y = 22;
  for (const std::string& line : options.caption) {
    y += 16;
    out += "<text x=\"" + svg_number(margin) + "\" y=\"" + svg_number(y) + "\" font-size=\"12\">" +
           xml_escaped(line) + "</text>\n";
  }
  out += "<text x=\"" + svg_number(margin) + "\" y=\"" + svg_number(header - 6) +
         "\" font-size=\"12\">world, object turned by " + angle + "</text>\n";
  out += "<text x=\"" + svg_number(2 * margin + side) + "\" y=\"" + svg_number(header - 6) +
         "\" font-size=\"12\">slice of the reference point's free space at " + angle + "</text>\n";

  out += "<g class=\"world\" clip-path=\"url(#" + id + "world-clip)\">\n" +
         world_fixed_svg(world_panel, world);
  out += outlines_svg(world_panel, options.outlines);
  if (witness) out += witness_svg(world_panel, world, *witness);
  out += highlight_svg(world_panel, world, witness, options, margin + side / 2);
  out += object_svg(world_panel, world,
                    object_transform(world_panel, world, world.reference, theta), id + "object");
  out += "</g>\n" + world_panel.frame() + world_panel.scale_bar();

  out += "<g class=\"slice\">\n" +
         slice_svg(slice_panel, slice, scene, threshold_shown, id + "slice-clip") + "</g>\n";
  out += slice_panel.frame() + slice_panel.scale_bar();
  // A start component too small to see gets an inset, magnified, in the panel's upper right.
  const double inset = side / 3;
  out += start_inset_svg(slice_panel, slice, scene, threshold_shown,
                         2 * margin + 2 * side - inset - 6, header + 6, inset, id + "inset-clip");
  std::string note = slice_summary(slice);
  if (scene.threshold && !threshold_shown)
    note += "; the threshold circle lies outside the picture";
  out += "<text x=\"" + svg_number(2 * margin + side) + "\" y=\"" + svg_number(header + side + 18) +
         "\" font-size=\"11\">" + xml_escaped(note) + "</text>\n";
  out += "<text x=\"" + svg_number(2 * margin + side) + "\" y=\"" + svg_number(header + side + 32) +
         "\" font-size=\"11\" fill=\"#555\">robots drawn as inscribed " +
         std::to_string(slice.disc_vertices) +
         "-gons; colours say what the exact slice proves</text>\n";
  out += legend + "</svg>\n";
  return out;
}

}  // namespace cagecheck
