#include "render/picture_panels.hpp"

#include "geometry/ring_geometry.hpp"

#include <cmath>
#include <cstdio>

namespace cagecheck::detail {
namespace {

// Colours of the legend; one place so that panels and legend agree.
constexpr const char* kObjectFill = "#f0b35a";
constexpr const char* kRobotFill = "#5b8ed6";
constexpr const char* kObstacleFill = "#7a7a7a";
constexpr const char* kCoveredFill = "#c8c8c8";
constexpr const char* kHeldFill = "#8fd18f";      // start component proven bounded within d
constexpr const char* kEscapingFill = "#f29b9b";  // proven unbounded or reaching beyond d
constexpr const char* kUnknownFill = "#f2e38c";   // this resolution proves neither
constexpr const char* kThresholdStroke = "#8a3fb5";
constexpr const char* kWitnessStroke = "#c0392b";

DrawPoint drawn(const Point2& p) {
  return DrawPoint{to_double(p.x), to_double(p.y)};
}

DrawCycle drawn(const Ring& ring) {
  DrawCycle c;
  for (const Point2& p : ring) c.push_back(drawn(p));
  return c;
}

std::string start_fill(const SliceDrawing& slice) {
  const SliceReport& r = slice.report;
  if (r.bounded == Knowledge::No || r.reaches_threshold == Knowledge::Yes) return kEscapingFill;
  if (r.bounded == Knowledge::Yes && r.reaches_threshold == Knowledge::No) return kHeldFill;
  return kUnknownFill;
}

}  // namespace

WorldGeometry world_geometry(const Scene& scene) {
  WorldGeometry w;
  w.object.push_back(drawn(scene.object.outer));
  for (const Ring& h : scene.object.holes) w.object.push_back(drawn(h));
  w.reference = drawn(scene.reference);
  for (const Point2& p : scene.object.outer) {
    w.rho =
        std::max(w.rho, std::hypot(to_double(p.x) - w.reference.x, to_double(p.y) - w.reference.y));
  }
  for (const Robot& r : scene.robots) w.robots.push_back({drawn(r.center), to_double(r.radius)});
  for (const Obstacle& o : scene.obstacles) w.obstacles.push_back(drawn(o.vertices));
  return w;
}

DrawBox world_box(const WorldGeometry& world, const EscapeWitness* witness) {
  DrawBox box;
  box.add_disc(world.reference, world.rho);
  for (const auto& [c, r] : world.robots) box.add_disc(c, r);
  for (const DrawCycle& o : world.obstacles) {
    for (const DrawPoint& p : o) box.add(p);
  }
  if (witness) {
    for (const WitnessPose& pose : witness->poses) box.add_disc(drawn(pose.position), world.rho);
  }
  return box.squared(0.05);
}

DrawBox slice_box(const std::vector<const SliceDrawing*>& slices, const Scene& scene,
                  bool& threshold_shown) {
  DrawBox box;
  const DrawPoint start = drawn(scene.reference);
  box.add(start);
  for (const SliceDrawing* s : slices) {
    for (const DrawFace& f : s->covered_faces) {
      for (const DrawCycle& c : f) {
        for (const DrawPoint& p : c) box.add(p);
      }
    }
    for (const DrawFace& f : s->start_faces) {
      for (const DrawCycle& c : f) {
        for (const DrawPoint& p : c) box.add(p);
      }
    }
  }
  threshold_shown = false;
  if (scene.threshold) {
    const double d = to_double(*scene.threshold);
    const double reach =
        std::max({box.xmax - start.x, start.x - box.xmin, box.ymax - start.y, start.y - box.ymin});
    if (d <= 1.5 * reach || box.empty()) {
      box.add_disc(start, d);
      threshold_shown = true;
    }
  }
  return box.squared(0.05);
}

DrawBox start_component_box(const SliceDrawing& slice, const Scene& scene) {
  DrawBox box;
  if (slice.start_unbounded) return box;
  box.add(drawn(scene.reference));
  for (const DrawFace& f : slice.start_faces) {
    for (const DrawCycle& c : f) {
      for (const DrawPoint& p : c) box.add(p);
    }
  }
  for (const DrawSegment& s : slice.start_slits) {
    box.add(s.first);
    box.add(s.second);
  }
  return box;
}

std::string object_transform(const SvgPanel& panel, const WorldGeometry& world,
                             const DrawPoint& position, double theta) {
  const DrawPoint ref = panel.pixel(world.reference);
  const DrawPoint at = panel.pixel(position);
  // y points down in pixels, so a counter-clockwise world turn is a negative SVG angle.
  return "translate(" + svg_number(at.x - ref.x) + " " + svg_number(at.y - ref.y) + ") rotate(" +
         svg_number(-theta * 180 / M_PI) + " " + svg_number(ref.x) + " " + svg_number(ref.y) + ")";
}

std::string world_fixed_svg(const SvgPanel& panel, const WorldGeometry& world) {
  std::string out;
  for (const DrawCycle& o : world.obstacles) {
    out += "<path d=\"" + panel.path_data({o}) + "\" fill=\"" + kObstacleFill +
           "\" stroke=\"#333\" stroke-width=\"1\"/>\n";
  }
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const auto& [c, r] = world.robots[i];
    out += panel.circle(c, r,
                        std::string("class=\"robot\" fill=\"") + kRobotFill +
                            "\" fill-opacity=\"0.8\" stroke=\"#1f3f73\" stroke-width=\"1\"");
    if (world.robots.size() <= 40) {
      const DrawPoint p = panel.pixel(c);
      out += "<text x=\"" + svg_number(p.x) + "\" y=\"" + svg_number(p.y + 4) +
             "\" font-size=\"10\" text-anchor=\"middle\" fill=\"#fff\">" + std::to_string(i) +
             "</text>\n";
    }
  }
  return out;
}

std::string object_svg(const SvgPanel& panel, const WorldGeometry& world,
                       const std::string& transform, const std::string& id) {
  std::string out = "<g";
  if (!id.empty()) out += " id=\"" + id + "\"";
  if (!transform.empty()) out += " transform=\"" + transform + "\"";
  out += "><path d=\"" + panel.path_data(world.object) + "\" fill=\"" + kObjectFill +
         "\" fill-opacity=\"0.85\" fill-rule=\"evenodd\" stroke=\"#8a5a12\" stroke-width=\"1.2\"/>";
  out += panel.cross(world.reference, 5, "stroke=\"#b00\" stroke-width=\"2\"");
  out += "</g>\n";
  return out;
}

std::string witness_path_svg(const SvgPanel& panel, const EscapeWitness& witness) {
  std::string points;
  for (const WitnessPose& pose : witness.poses) {
    const DrawPoint p = panel.pixel(drawn(pose.position));
    points += svg_number(p.x) + "," + svg_number(p.y) + " ";
  }
  return std::string("<polyline class=\"witness-path\" points=\"") + points +
         "\" fill=\"none\" stroke=\"" + kWitnessStroke +
         "\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
}

std::string slice_svg(const SvgPanel& panel, const SliceDrawing& slice, const Scene& scene,
                      bool threshold_shown, const std::string& clip_id) {
  std::string out = "<g clip-path=\"url(#" + clip_id + ")\">\n";
  const std::string fill = start_fill(slice);
  if (slice.start_unbounded) {
    out += "<path class=\"start-component\" d=\"" + panel.outside_path_data(slice.unbounded_holes) +
           "\" fill=\"" + fill + "\" fill-rule=\"evenodd\"/>\n";
  }
  for (const DrawFace& f : slice.start_faces) {
    out += "<path class=\"start-component\" d=\"" + panel.path_data(f) + "\" fill=\"" + fill +
           "\" fill-rule=\"evenodd\"/>\n";
  }
  std::string covered;
  for (const DrawFace& f : slice.covered_faces) covered += panel.path_data(f);
  out += "<path class=\"c-obstacles\" d=\"" + covered + "\" fill=\"" + kCoveredFill +
         "\" fill-rule=\"evenodd\"/>\n";
  out += "<path d=\"" + panel.segments_data(slice.boundary) +
         "\" fill=\"none\" stroke=\"#555\" stroke-width=\"0.8\"/>\n";
  if (!slice.start_slits.empty()) {
    out += "<path class=\"start-slits\" d=\"" + panel.segments_data(slice.start_slits) +
           "\" fill=\"none\" stroke=\"#1e7b1e\" stroke-width=\"2\"/>\n";
  }
  const DrawPoint start{to_double(scene.reference.x), to_double(scene.reference.y)};
  if (threshold_shown && scene.threshold) {
    out += panel.circle(start, to_double(*scene.threshold),
                        std::string("fill=\"none\" stroke=\"") + kThresholdStroke +
                            "\" stroke-width=\"1.2\" stroke-dasharray=\"6 4\"");
  }
  if (slice.farthest) {
    const DrawPoint a = panel.pixel(start);
    const DrawPoint b = panel.pixel(*slice.farthest);
    out += "<path d=\"M" + svg_number(a.x) + " " + svg_number(a.y) + "L" + svg_number(b.x) + " " +
           svg_number(b.y) +
           "\" stroke=\"#1e7b1e\" stroke-width=\"1\" stroke-dasharray=\"3 2\"/>\n";
    out += panel.circle(*slice.farthest, panel.box().width() / 150, "fill=\"#1e7b1e\"");
  }
  out += "</g>\n";
  out += panel.cross(start, 5, "stroke=\"#b00\" stroke-width=\"2\"");
  return out;
}

std::string slice_summary(const SliceDrawing& slice) {
  const SliceReport& r = slice.report;
  if (r.penetrating()) {
    std::string s = "the object overlaps";
    for (const Penetration& p : r.penetrations) s += " " + p.element;
    return s + " at this orientation";
  }
  auto word = [](Knowledge k, const char* yes, const char* no) {
    return std::string(
        k == Knowledge::Yes ? yes : (k == Knowledge::No ? no : "unknown at this resolution"));
  };
  std::string s = "start component: " + word(r.bounded, "bounded", "unbounded");
  if (r.threshold) s += "; beyond d: " + word(r.reaches_threshold, "reaches", "stays within");
  if (slice.farthest) {
    const double dx = slice.farthest->x - to_double(r.reference.x);
    const double dy = slice.farthest->y - to_double(r.reference.y);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "; farthest drawn point %.4g from start",
                  std::hypot(dx, dy));
    s += buffer;
  }
  return s;
}

std::string legend_svg(double left, double top, double width, double& height) {
  struct Item {
    const char* fill;
    const char* label;
    bool line;
  };
  const Item items[] = {
      {kObjectFill, "object (reference point: red cross)", false},
      {kRobotFill, "robot", false},
      {kObstacleFill, "obstacle", false},
      {kCoveredFill, "C-obstacles (robots as inscribed polygons)", false},
      {kHeldFill, "start's free component: proven bounded within d", false},
      {kEscapingFill, "start's free component: proven unbounded or reaching past d", false},
      {kUnknownFill, "start's free component: not decided at this resolution", false},
      {kThresholdStroke, "threshold circle (radius d about the start)", true},
      {"#1e7b1e", "farthest point of the component from the start", true},
      {kWitnessStroke, "escape path of the reference point", true},
  };
  const double column = width / 2;
  std::string out = "<g class=\"legend\" font-size=\"11\" fill=\"#222\">\n";
  int i = 0;
  for (const Item& item : items) {
    const double x = left + (i % 2) * column;
    const double y = top + (i / 2) * 18;
    if (item.line) {
      out += "<path d=\"M" + svg_number(x) + " " + svg_number(y + 6) + "h14\" stroke=\"" +
             item.fill + "\" stroke-width=\"2\" stroke-dasharray=\"4 2\"/>";
    } else {
      out += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) +
             "\" width=\"14\" height=\"12\" fill=\"" + item.fill +
             "\" stroke=\"#555\" stroke-width=\"0.5\"/>";
    }
    out += "<text x=\"" + svg_number(x + 20) + "\" y=\"" + svg_number(y + 10) + "\">" + item.label +
           "</text>\n";
    ++i;
  }
  out += "</g>\n";
  height = ((i + 1) / 2) * 18;
  return out;
}

std::string start_inset_svg(const SvgPanel& panel, const SliceDrawing& slice, const Scene& scene,
                            bool threshold_shown, double x, double y, double size,
                            const std::string& clip_id) {
  const DrawBox component = start_component_box(slice, scene);
  const double extent = std::max(component.width(), component.height());
  // Too small to see, but not a point: a degenerate component (an immobilized start) has nothing
  // to magnify.
  if (component.empty() || extent >= 0.08 * panel.box().width() ||
      extent <= 1e-6 * panel.box().width())
    return {};
  const DrawBox zoomed = component.squared(0.6);
  const SvgPanel inset(zoomed, x, y, size);
  char factor[32];
  std::snprintf(factor, sizeof factor, "zoom x%.0f", panel.box().width() / zoomed.width());
  std::string out = "<g class=\"inset\"><defs>" + inset.clip_definition(clip_id) + "</defs>";
  out += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
         svg_number(size) + "\" height=\"" + svg_number(size) + "\" fill=\"#fff\"/>\n";
  out +=
      slice_svg(inset, slice, scene, threshold_shown, clip_id) + inset.frame() + inset.scale_bar();
  out += "<text x=\"" + svg_number(x + 6) + "\" y=\"" + svg_number(y + 12) +
         "\" font-size=\"10\">" + factor + "</text></g>\n";
  return out;
}

}  // namespace cagecheck::detail
