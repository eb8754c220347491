// `cagecheck report`: one self-contained HTML page with a verdict and its evidence
// (docs/rendering.md). Everything is inline: the SVG panels, the style and the script; the page
// loads nothing. Picture coordinates are doubles; the verdict and its numbers come from `verify`.
#include <cagecheck/render/html_report.hpp>

#include "render/picture_panels.hpp"
#include "render/report_assets.hpp"
#include "render/report_sections.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cagecheck {
namespace {

using namespace detail;
using nlohmann::json;

constexpr double kSide = 440;
constexpr double kMargin = 8;

std::string degrees(double radians) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4g\xC2\xB0", radians * 180 / M_PI);
  return b;
}

std::string number(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// One slider position: an exact rotation and what it stands for.
struct SliderStop {
  ExactRotation rotation;
  std::string label;
};

// The start slice (theta = 0 exactly), then each arc's sample (subsampled evenly down to
// max_slices), or evenly spaced orientations when no arc graph was built.
std::vector<SliderStop> slider_stops(const VerifyReport& v, int max_slices) {
  std::vector<SliderStop> stops{{identity_rotation(), "start pose, exact \xCE\xB8 = 0"}};
  const std::size_t wanted = static_cast<std::size_t>(std::max(1, max_slices - 1));
  if (!v.arc_spans.empty()) {
    const std::size_t n = v.arc_spans.size();
    const std::size_t count = std::min(n, wanted);
    for (std::size_t k = 0; k < count; ++k) {
      const ArcSpan& a = v.arc_spans[k * n / count];
      std::string label = "sample of arc [" + degrees(a.lo) + ", " + degrees(a.hi) + "]";
      if (v.verdict == Verdict::Caged)
        label += a.reached ? ", reached from the start" : ", not reached from the start";
      if (v.verdict == Verdict::Undecided && a.unresolved)
        label += ", unresolved: the proofs still disagree here";
      stops.push_back({a.sample, label});
    }
    // A symmetric object's spans repeat its period's arcs round the circle: say so beside a
    // count that would otherwise disagree with the report's arcs row.
    if (count < n)
      stops.front().label += " (" + std::to_string(count) + " of " + std::to_string(n) +
                             (v.symmetry > 1 ? " arcs round the circle" : " arcs") + " shown)";
  } else {
    for (std::size_t k = 1; k <= wanted; ++k) {
      stops.push_back(
          {rotation_near(2 * M_PI * static_cast<double>(k) / static_cast<double>(wanted + 1), 1e-6),
           "evenly spaced orientation (no arc graph was needed)"});
    }
  }
  return stops;
}

// The arcs an undecided run left unresolved, merged where they touch, in degrees.
std::vector<std::pair<double, double>> unresolved_ranges(const VerifyReport& v) {
  std::vector<std::pair<double, double>> out;
  for (const ArcSpan& a : v.arc_spans) {
    if (!a.unresolved) continue;
    if (!out.empty() && std::abs(out.back().second - a.lo) < 1e-12) {
      out.back().second = a.hi;
    } else {
      out.emplace_back(a.lo, a.hi);
    }
  }
  return out;
}

std::string unresolved_text(const VerifyReport& v) {
  std::string out;
  for (const auto& [lo, hi] : unresolved_ranges(v)) {
    if (!out.empty()) out += ", ";
    out += "[";
    out += degrees(lo);
    out += ", ";
    out += degrees(hi);
    out += "]";
  }
  return out;
}

// A bar over a full turn: yellow where the proofs still disagree (undecided).
std::string unresolved_bar(const VerifyReport& v) {
  const auto ranges = unresolved_ranges(v);
  if (ranges.empty()) return {};
  const double width = 600, height = 10;
  std::string out = "<svg id=\"unresolved-bar\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    svg_number(width) + "\" height=\"" + svg_number(height + 14) +
                    "\" font-family=\"sans-serif\" font-size=\"10\">";
  out += "<rect x=\"0\" y=\"0\" width=\"" + svg_number(width) + "\" height=\"" +
         svg_number(height) + "\" fill=\"#e8e8e8\"/>";
  for (const auto& [lo, hi] : ranges) {
    out += "<rect class=\"unresolved\" x=\"" + svg_number(lo / (2 * M_PI) * width) +
           "\" y=\"0\" width=\"" + svg_number(std::max(1.0, (hi - lo) / (2 * M_PI) * width)) +
           "\" height=\"" + svg_number(height) + "\" fill=\"#e0c000\"/>";
  }
  for (int deg = 0; deg <= 360; deg += 90) {
    const char* anchor = deg == 0 ? "start" : deg == 360 ? "end" : "middle";
    out += "<text x=\"" + svg_number(deg / 360.0 * width) + "\" y=\"" + svg_number(height + 11) +
           "\" text-anchor=\"" + anchor + "\">" + std::to_string(deg) + "\xC2\xB0</text>";
  }
  return out + "</svg>";
}

std::string facts_table(const Scene& scene, const VerifyReport& v) {
  FactRows rows;
  rows.push_back(
      {"mode", v.mode == VerifyMode::Certified
                   ? "certified (proof over every orientation)"
                   : "sampled (the paper's Prop. 2 at samples; proves nothing between them)"});
  rows.push_back({"threshold d", v.threshold ? number(to_double(*v.threshold)) : "infinity"});
  rows.push_back({"robots", std::to_string(scene.robots.size())});
  rows.push_back({"arcs", std::to_string(v.arcs) + arcs_period_words(v.symmetry)});
  rows.push_back({"seconds", number(v.seconds)});
  if (const auto& c = v.cage; c && proves_closure(v.verdict)) {
    rows.push_back({"orientations reached", orientations_text(*c, v.symmetry)});
    if (v.verdict == Verdict::Immobilized) {
      rows.push_back(
          {"largest displacement", "none: the touching robots leave the object no motion at all"});
    } else {
      rows.push_back({"largest displacement", "between " + number(c->max_displacement_lower) +
                                                  " and " + number(c->max_displacement_upper)});
      if (c->bounds_gap) {
        rows.push_back({"bounds", number(*c->bounds_gap * 100) + "% apart" +
                                      (c->bounds_note.empty() ? "" : ": " + c->bounds_note)});
      }
    }
  }
  if (v.verdict == Verdict::Undecided) {
    const std::string arcs = unresolved_text(v);
    rows.push_back({"unresolved orientations",
                    arcs.empty()
                        ? "not known (the run stopped before its last arc graph was searched)"
                        : arcs});
  }
  if (v.verdict == Verdict::Escapes && v.witness) {
    rows.push_back({"escape witness", std::to_string(v.witness->poses.size()) +
                                          " poses, checked by the independent validator"});
  }
  if (v.unresolved) rows.push_back({"finest arc", degrees(v.unresolved->finest_arc)});
  if (!v.reason.empty()) rows.push_back({"note", v.reason});
  return facts_html(rows);
}

// Caged: the reachable orientations as outlines of the object at both ends of the range, drawn
// behind the robots (a filled copy over a robot looked like a penetration).
std::string orientation_limits_svg(const SvgPanel& panel, const WorldGeometry& world,
                                   const VerifyReport& v) {
  if (v.verdict != Verdict::Caged || !v.cage || v.cage->full_turn) return {};
  std::string out = "<g class=\"orientation-limits\">";
  for (double t : {v.cage->orientation_min, v.cage->orientation_max}) {
    out += "<path d=\"" + panel.path_data(world.object) + "\" transform=\"" +
           object_transform(panel, world, world.reference, t) +
           "\" fill=\"none\" fill-rule=\"evenodd\" stroke=\"#8a5a12\" stroke-width=\"1\" "
           "stroke-dasharray=\"4 3\"/>";
  }
  return out + "</g>\n";
}

// Caged: the displacement bounds as circles about the start, above the object.
std::string displacement_svg(const SvgPanel& panel, const WorldGeometry& world,
                             const VerifyReport& v) {
  if (v.verdict != Verdict::Caged || !v.cage) return {};
  const CageBounds& c = *v.cage;
  std::string out = "<g class=\"cage-evidence\">";
  out += panel.circle(world.reference, c.max_displacement_upper,
                      "fill=\"none\" stroke=\"#1e7b1e\" stroke-width=\"1.5\"");
  if (c.max_displacement_lower > 0) {
    out += panel.circle(
        world.reference, c.max_displacement_lower,
        "fill=\"none\" stroke=\"#1e7b1e\" stroke-width=\"1\" stroke-dasharray=\"3 3\"");
  }
  return out + "</g>\n";
}

// Each neighbour pair as a row over [0, 360) degrees: green where the pair is closed, red at
// the sample orientations where it is open.
std::string strip_chart(const DecentralReport& d) {
  const double label_width = 110, chart_width = 720, row = 16;
  const double height = row * static_cast<double>(d.robots.size()) + 30;
  std::string out = "<svg id=\"strip-chart\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    svg_number(label_width + chart_width + 20) + "\" height=\"" +
                    svg_number(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  const double step = d.variant == DecentralVariant::Sampled ? d.dtheta_degrees : 360.0;
  for (std::size_t i = 0; i < d.robots.size(); ++i) {
    const RobotResult& r = d.robots[i];
    const double y = row * static_cast<double>(i);
    std::string label =
        "r" + std::to_string(r.pair.robot) + " \xE2\x80\x93 r" + std::to_string(r.pair.successor);
    if (!r.clear_of_object) label += " (A) fails";
    out += "<text x=\"0\" y=\"" + svg_number(y + 11) + "\">" + label + "</text>";
    const bool all_open = d.variant == DecentralVariant::MinWidth && !r.pair.closed;
    out += "<rect class=\"pair\" data-closed=\"" + std::string(r.pair.closed ? "1" : "0") +
           "\" x=\"" + svg_number(label_width) + "\" y=\"" + svg_number(y + 2) + "\" width=\"" +
           svg_number(chart_width) + "\" height=\"" + svg_number(row - 4) + "\" fill=\"" +
           (all_open ? "#e05555" : "#7cc47c") + "\"/>";
    for (double t : r.pair.open_orientations) {
      double deg = std::fmod(t * 180 / M_PI, 360.0);
      if (deg < 0) deg += 360;
      out += "<rect x=\"" + svg_number(label_width + (deg - step / 2) / 360 * chart_width) +
             "\" y=\"" + svg_number(y + 2) + "\" width=\"" +
             svg_number(std::max(1.0, step / 360 * chart_width)) + "\" height=\"" +
             svg_number(row - 4) + "\" fill=\"#e05555\"/>";
    }
    out += "\n";
  }
  const double axis = row * static_cast<double>(d.robots.size()) + 14;
  for (int deg = 0; deg <= 360; deg += 45) {
    out += "<text x=\"" + svg_number(label_width + deg / 360.0 * chart_width) + "\" y=\"" +
           svg_number(axis) + "\" text-anchor=\"middle\">" + std::to_string(deg) +
           "\xC2\xB0</text>";
  }
  return out + "\n</svg>\n";
}

// The slice panel follows the witness animation: slices at the witness's own (exact) pose
// rotations, distinct ones, at most kWitnessSlices of them evenly chosen; the animation shows
// the one nearest the current angle.
std::vector<std::size_t> witness_slice_poses(const EscapeWitness* witness) {
  constexpr std::size_t kWitnessSlices = 24;
  std::vector<std::size_t> out;
  if (!witness) return out;
  std::vector<std::size_t> distinct;
  for (std::size_t i = 0; i < witness->poses.size(); ++i) {
    if (distinct.empty() || witness->poses[i].theta != witness->poses[distinct.back()].theta)
      distinct.push_back(i);
  }
  const std::size_t count = std::min(distinct.size(), kWitnessSlices);
  for (std::size_t k = 0; k < count; ++k) out.push_back(distinct[k * distinct.size() / count]);
  return out;
}

std::string svg_open(const std::string& attributes) {
  const double panel_size = kSide + 2 * kMargin;
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(panel_size) +
         "\" height=\"" + svg_number(panel_size) + "\" font-family=\"sans-serif\" " + attributes +
         ">\n";
}

std::string world_view(const SvgPanel& panel, const WorldGeometry& world, const VerifyReport& v,
                       const EscapeWitness* witness) {
  std::string svg = svg_open("id=\"world\"") + "<defs>" + panel.clip_definition("world-clip") +
                    "</defs>\n<g clip-path=\"url(#world-clip)\">\n" +
                    orientation_limits_svg(panel, world, v) + world_fixed_svg(panel, world);
  if (witness) svg += witness_path_svg(panel, *witness);
  svg += object_svg(panel, world, "", "object");
  svg += displacement_svg(panel, world, v);
  return svg + "</g>\n" + panel.frame() + panel.scale_bar() + "</svg>\n";
}

// The slice panel: one view per slice (the slider's, then the witness's), hidden but the first,
// its start-component inset clipped on its own; with what the script shows beside each.
struct SliceViews {
  std::string svg;
  json stops = json::array();
  json witness_stops = json::array();
};

SliceViews slice_views(const SvgPanel& panel, const Scene& scene, bool threshold_shown,
                       const std::vector<SliderStop>& stops,
                       const std::vector<SliceDrawing>& slices, const EscapeWitness* witness,
                       const std::vector<std::size_t>& witness_poses,
                       const std::vector<SliceDrawing>& witness_slices) {
  const double inset = kSide / 3;
  const auto view = [&](const std::string& classes, const std::string& id, bool hidden,
                        const SliceDrawing& drawing, const std::string& inset_clip) {
    return "<g class=\"" + classes + "\" id=\"" + id + "\"" +
           (hidden ? " style=\"display:none\"" : "") + ">\n" +
           slice_svg(panel, drawing, scene, threshold_shown, "slice-clip") +
           start_inset_svg(panel, drawing, scene, threshold_shown, kMargin + kSide - inset - 6,
                           kMargin + 6, inset, inset_clip) +
           "</g>\n";
  };
  SliceViews out;
  out.svg = svg_open("id=\"slices\" data-shown=\"0\"") + "<defs>" +
            panel.clip_definition("slice-clip") + "</defs>\n";
  for (std::size_t k = 0; k < slices.size(); ++k) {
    out.svg += view("slice-view", "slice-" + std::to_string(k), k != 0, slices[k],
                    "inset-clip-" + std::to_string(k));
    const double theta = stops[k].rotation.angle_estimate();
    out.stops.push_back({{"theta", theta},
                         {"degrees", theta * 180 / M_PI},
                         {"label", stops[k].label},
                         {"summary", slice_summary(slices[k])}});
  }
  for (std::size_t k = 0; k < witness_slices.size(); ++k) {
    out.svg += view("slice-view witness-slice", "witness-slice-" + std::to_string(k), true,
                    witness_slices[k], "inset-clip-w" + std::to_string(k));
    const double theta = witness->poses[witness_poses[k]].theta;
    out.witness_stops.push_back({{"theta", theta}, {"summary", slice_summary(witness_slices[k])}});
  }
  out.svg += panel.frame() + panel.scale_bar() + "</svg>\n";
  return out;
}

// What the script reads: the slider's stops, the world panel's mapping, the witness.
json page_data(const SliceViews& views, const SvgPanel& world_panel, const WorldGeometry& world,
               const EscapeWitness* witness) {
  json data{{"stops", views.stops},
            {"animation_ms", 6000},
            {"world",
             {{"left", kMargin},
              {"top", kMargin},
              {"scale", world_panel.pixels(1.0)},
              {"xmin", world_panel.box().xmin},
              {"ymax", world_panel.box().ymax},
              {"ref", {world.reference.x, world.reference.y}},
              {"rho", world.rho}}}};
  if (witness) {
    json poses = json::array();
    for (const WitnessPose& p : witness->poses)
      poses.push_back({to_double(p.position.x), to_double(p.position.y), p.theta});
    data["witness"] = poses;
    data["witness_slices"] = views.witness_stops;
  }
  return data;
}

std::string world_caption(const VerifyReport& v, bool witness) {
  std::string html = "<figcaption>World: robots (numbered), obstacles, the object";
  if (witness) html += "; dashed red: the reference point's escape path";
  if (v.verdict == Verdict::Caged) {
    html +=
        "; green circles: upper (solid) and lower (dashed) bounds on how far the reference point "
        "can move";
    if (v.cage && !v.cage->full_turn) {
      html +=
          "; dashed brown outlines, behind the robots: the object turned to both ends of its "
          "reachable "
          "orientations about its start (where it may turn, not where it may go)";
    }
  } else if (v.verdict == Verdict::Immobilized) {
    html += "; immobilized: the object cannot move at all";
  }
  return html + ".</figcaption>";
}

std::string slice_caption(int disc_vertices) {
  return "<figcaption>Slice of the reference point's free space at the slider's orientation; "
         "robots "
         "as inscribed " +
         std::to_string(disc_vertices) +
         "-gons. Green: proven bounded within d; red: proven "
         "unbounded or reaching past d; yellow: not decided at this resolution; grey: C-obstacles; "
         "dashed purple: threshold circle.</figcaption>";
}

// The slider, the unresolved orientations of an undecided run, the witness's player.
std::string controls_html(const VerifyReport& v, std::size_t slider_stops, bool witness) {
  std::string html =
      "<div class=\"controls\"><label for=\"theta-slider\">orientation</label> <input "
      "type=\"range\" id=\"theta-slider\" min=\"0\" max=\"" +
      std::to_string(slider_stops - 1) +
      "\" value=\"0\" step=\"1\"><br><span id=\"slice-label\"></span><br><span "
      "id=\"slice-summary\"></span></div>\n";
  if (v.verdict == Verdict::Undecided) {
    const std::string bar = unresolved_bar(v);
    html += bar.empty() ? "<p id=\"unresolved\">Unresolved orientations: not known (the run "
                          "stopped before its last "
                          "arc graph was searched).</p>\n"
                        : "<p id=\"unresolved\">Unresolved orientations (yellow): the outer bound "
                          "lets the object "
                          "escape there and no escape is proven yet.<br>" +
                              bar + "</p>\n";
  }
  if (witness) {
    html +=
        "<div class=\"controls\"><button id=\"play\" type=\"button\">Play</button> <input "
        "type=\"range\" id=\"witness-time\" "
        "min=\"0\" max=\"1000\" value=\"0\"> <span id=\"witness-label\">escape "
        "witness</span></div>\n";
  }
  return html;
}

std::string decentral_html(const DecentralReport& d) {
  return "<h2>Decentralized test (the paper's section 5)</h2>\n<p id=\"decentral-verdict\">Team "
         "verdict: <b>" +
         std::string(d.closed ? "closed" : "open") + "</b> (" +
         (d.variant == DecentralVariant::Sampled
              ? "sampled every " + number(d.dtheta_degrees) + "\xC2\xB0"
              : std::string("min-width rule")) +
         "). Each row is a neighbour pair in polar order; red marks the orientations where the "
         "pair's "
         "C-obstacles do not meet.</p>\n" +
         strip_chart(d);
}

}  // namespace

std::string html_report(const Scene& scene, const VerifyReport& v, const DecentralReport& d,
                        const HtmlReportOptions& options, const ReportQuality& quality) {
  const std::vector<SliderStop> stops = slider_stops(v, options.max_slices);
  std::vector<SliceDrawing> slices;
  slices.reserve(stops.size());
  for (const SliderStop& s : stops)
    slices.push_back(draw_slice(scene, s.rotation, options.disc_vertices));
  const EscapeWitness* witness = v.verdict == Verdict::Escapes && v.witness ? &*v.witness : nullptr;
  const std::vector<std::size_t> witness_poses = witness_slice_poses(witness);
  std::vector<SliceDrawing> witness_slices;
  for (std::size_t i : witness_poses) {
    witness_slices.push_back(draw_slice(scene, witness->poses[i].rotation, options.disc_vertices));
  }
  std::vector<const SliceDrawing*> all;
  for (const SliceDrawing& s : slices) all.push_back(&s);
  for (const SliceDrawing& s : witness_slices) all.push_back(&s);

  const WorldGeometry world = world_geometry(scene);
  const SvgPanel world_panel(world_box(world, witness), kMargin, kMargin, kSide);
  bool threshold_shown = false;
  const SvgPanel slice_panel(slice_box(all, scene, threshold_shown), kMargin, kMargin, kSide);
  const SliceViews views = slice_views(slice_panel, scene, threshold_shown, stops, slices, witness,
                                       witness_poses, witness_slices);

  const std::string title = options.scene_label.empty()
                                ? (scene.name.empty() ? scene.source : scene.name)
                                : options.scene_label;
  const std::string verdict = verdict_name(v.verdict);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>cagecheck: " +
      xml_escaped(title) + "</title>\n<style>" + kReportStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + xml_escaped(title) + "</h1>\n";
  html += "<p>Verdict: <span id=\"verdict\" class=\"verdict " + verdict + "\">" + verdict +
          "</span></p>\n";
  html += facts_table(scene, v);
  html += "<div class=\"views\">\n<figure>" + world_view(world_panel, world, v, witness) +
          world_caption(v, witness != nullptr) + "</figure>\n<figure>" + views.svg +
          slice_caption(options.disc_vertices) + "</figure>\n</div>\n";
  html += controls_html(v, slices.size(), witness != nullptr);
  if (quality.margin) html += margin_section(scene, *quality.margin);
  if (quality.energy) html += energy_section(scene, *quality.energy);
  for (const RegionReport& r : quality.regions) html += region_section(scene, r);
  html += decentral_html(d);
  html += "<script type=\"application/json\" id=\"report-data\">" +
          page_data(views, world_panel, world, witness).dump() + "</script>\n";
  html += std::string("<script>") + kReportScript + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace cagecheck
