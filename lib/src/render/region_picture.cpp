// A caging region drawn (docs/rendering.md): the merged cells of each class under the world.
// Doubles only, for drawing: the classes come from the exact report.
#include <cagecheck/render/region_picture.hpp>

#include <cagecheck/geometry/number_text.hpp>

#include "render/picture_panels.hpp"
#include "render/svg_canvas.hpp"

namespace cagecheck {
namespace {

using detail::DrawBox;
using detail::svg_number;
using detail::SvgPanel;
using detail::xml_escaped;

struct ClassStyle {
  RegionClass kind;
  const char* fill;
  const char* words;
};

constexpr const char* kClosedFill = "#a9c8ee";
constexpr const char* kFalseFill = "#b02020";
constexpr const char* kMissedFill = "#f0a030";

constexpr ClassStyle kStyles[] = {
    {RegionClass::Caged, "#8fd18f", "caged: every placement cages the object"},
    {RegionClass::Escapes, "#f0a8a8", "escapes: every placement lets it escape"},
    {RegionClass::Overlaps, "#c8c8c8", "overlaps: every placement overlaps the object"},
    {RegionClass::Undecided, "#f3e08a", "undecided: at the resolution, or a limit"}};

std::vector<DrawCycle> cycles(const std::vector<PolygonWithHoles>& polygons) {
  std::vector<DrawCycle> out;
  const auto ring = [](const Ring& r) {
    DrawCycle c;
    for (const Point2& p : r) c.push_back({to_double(p.x), to_double(p.y)});
    return c;
  };
  for (const PolygonWithHoles& p : polygons) {
    out.push_back(ring(p.outer));
    for (const Ring& h : p.holes) out.push_back(ring(h));
  }
  return out;
}

// The robots, robot K dashed (its place in the file), the others as in every picture.
std::string robots_svg(const SvgPanel& panel, const Scene& scene, std::size_t k) {
  std::string out;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const DrawPoint c{to_double(scene.robots[i].center.x), to_double(scene.robots[i].center.y)};
    const double r = to_double(scene.robots[i].radius);
    out += panel.circle(c, r,
                        i == k ? "class=\"region-robot\" fill=\"none\" stroke=\"#1f3f73\" "
                                 "stroke-width=\"1.5\" stroke-dasharray=\"5 3\""
                               : "class=\"robot\" fill=\"#4a7fd0\" fill-opacity=\"0.8\" "
                                 "stroke=\"#1f3f73\" stroke-width=\"1\"");
    const DrawPoint p = panel.pixel(c);
    out += "<text x=\"" + svg_number(p.x) + "\" y=\"" + svg_number(p.y + 4) +
           "\" font-size=\"10\" text-anchor=\"middle\" fill=\"" + (i == k ? "#1f3f73" : "#fff") +
           "\">" + std::to_string(i) + "</text>\n";
  }
  return out;
}

struct Fill {
  std::string cls;
  const char* colour;
  std::vector<PolygonWithHoles> polygons;
};

// One panel: the fills under the box's outline, the obstacles, the object and the robots.
std::string panel_svg(const SvgPanel& panel, const Scene& scene, const RegionReport& report,
                      const detail::WorldGeometry& world, const std::vector<Fill>& fills,
                      const std::string& id) {
  std::string out = "<g class=\"region-panel\" clip-path=\"url(#" + id + "-clip)\">\n";
  for (const Fill& f : fills) {
    const std::vector<DrawCycle> c = cycles(f.polygons);
    if (c.empty()) continue;
    out += "<path class=\"" + f.cls + "\" d=\"" + panel.path_data(c) + "\" fill=\"" + f.colour +
           "\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
  }
  const DrawPoint lo = panel.pixel({to_double(report.box.x0), to_double(report.box.y1)});
  const DrawPoint hi = panel.pixel({to_double(report.box.x1), to_double(report.box.y0)});
  out += "<rect x=\"" + svg_number(lo.x) + "\" y=\"" + svg_number(lo.y) + "\" width=\"" +
         svg_number(hi.x - lo.x) + "\" height=\"" + svg_number(hi.y - lo.y) +
         "\" fill=\"none\" stroke=\"#777\" stroke-dasharray=\"2 2\"/>\n";
  for (const DrawCycle& o : world.obstacles)
    out += "<path d=\"" + panel.path_data({o}) + "\" fill=\"#777\" stroke=\"#333\"/>\n";
  out += detail::object_svg(panel, world, "", id + "-object");
  out += robots_svg(panel, scene, report.robot);
  return out + "</g>\n" + panel.frame() + panel.scale_bar();
}

// A legend row: a swatch and its words, at (left, y).
std::string legend_row(double left, double y, const char* colour, const std::string& words) {
  return "<rect x=\"" + svg_number(left) + "\" y=\"" + svg_number(y - 10) +
         "\" width=\"14\" height=\"12\" fill=\"" + colour + "\" stroke=\"#555\"/><text x=\"" +
         svg_number(left + 20) + "\" y=\"" + svg_number(y) + "\" font-size=\"12\">" +
         xml_escaped(words) + "</text>\n";
}

std::string legend(const RegionReport& report, double left, double top) {
  std::string out;
  double y = top;
  for (const ClassStyle& s : kStyles) {
    out += legend_row(left, y, s.fill,
                      std::string(s.words) + " (area " + number_text(report.area(s.kind), 4) + ")");
    y += 18;
  }
  return out;
}

std::string decentral_legend(const DecentralMap& map, double left, double top) {
  return legend_row(
             left, top, kClosedFill,
             "the decentralized test says closed (area " + number_text(map.closed_area, 4) + ")") +
         legend_row(left, top + 18, kFalseFill,
                    "false closure: closed where every placement escapes (area " +
                        number_text(map.false_closure_area, 4) + ")") +
         legend_row(left, top + 36, kMissedFill,
                    "missed closure: open where every placement cages (area " +
                        number_text(map.missed_closure_area, 4) + ")") +
         "<text x=\"" + svg_number(left) + "\" y=\"" + svg_number(top + 54) +
         "\" font-size=\"11\" fill=\"#555\">" +
         xml_escaped(std::string("the test's answer at each cell's centre") +
                     (map.preconditions_met ? "" : "; its assumptions fail for this scene")) +
         "</text>\n";
}

}  // namespace

std::string region_svg(const Scene& scene, const RegionReport& report,
                       const std::string& id_prefix) {
  const detail::WorldGeometry world = detail::world_geometry(scene);
  DrawBox box = detail::world_box(world, nullptr);
  box.add({to_double(report.box.x0), to_double(report.box.y0)});
  box.add({to_double(report.box.x1), to_double(report.box.y1)});
  box = box.squared(0.02);
  const bool both = report.decentral.has_value();
  constexpr double margin = 16;
  const double side = both ? 440 : 560;
  const double header = 28 + 16 * 2 + 8;
  const double width = (both ? 2 * side + 3 * margin : side + 2 * margin);
  const double height = header + side + 16 + 4 * 18 + margin;
  const SvgPanel exact(box, margin, header, side);
  const SvgPanel fast(box, 2 * margin + side, header, side);
  const std::string id = id_prefix + "region";
  std::string out =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width) + "\" height=\"" +
      svg_number(height) + "\" viewBox=\"0 0 " + svg_number(width) + " " + svg_number(height) +
      "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"#fff\"/>\n<defs>" +
      exact.clip_definition(id + "-clip") +
      (both ? fast.clip_definition(id + "-decentral-clip") : std::string()) + "</defs>\n";
  const std::string title = scene.name.empty() ? scene.source : scene.name;
  out += "<text x=\"" + svg_number(margin) + "\" y=\"22\" font-size=\"16\" font-weight=\"bold\">" +
         xml_escaped(title) + "</text>\n";
  out += "<text x=\"" + svg_number(margin) + "\" y=\"40\" font-size=\"12\">" +
         xml_escaped("caging region of robots[" + std::to_string(report.robot) +
                     "] (dashed: its place), the others fixed; resolution " +
                     exact_or_number_text(report.resolution)) +
         "</text>\n";
  out += "<text x=\"" + svg_number(margin) + "\" y=\"56\" font-size=\"12\">" +
         xml_escaped("each cell proven for every centre in it; beyond the default box: " +
                     std::string(verdict_name(report.without)) + ", as without the robot") +
         "</text>\n";
  std::vector<Fill> classes;
  for (const ClassStyle& s : kStyles)
    classes.push_back(
        {"region-" + std::string(region_class_name(s.kind)), s.fill, report.merged(s.kind)});
  out += panel_svg(exact, scene, report, world, classes, id);
  out += legend(report, margin, header + side + 24);
  if (both) {
    const std::vector<Fill> fills{
        {"decentral-closed", kClosedFill, report.merged_decentral("closed")},
        {"decentral-false-closure", kFalseFill, report.merged_decentral("false-closure")},
        {"decentral-missed-closure", kMissedFill, report.merged_decentral("missed-closure")}};
    out += panel_svg(fast, scene, report, world, fills, id + "-decentral");
    out += decentral_legend(*report.decentral, 2 * margin + side, header + side + 24);
  }
  return out + "</svg>\n";
}

}  // namespace cagecheck
