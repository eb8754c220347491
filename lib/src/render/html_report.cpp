// `cagecheck report`: one self-contained HTML page with a verdict and its evidence
// (docs/rendering.md). Everything is inline: the SVG panels, the style and the script; the page
// loads nothing. Picture coordinates are doubles; the verdict and its numbers come from `verify`.
#include <cagecheck/render/html_report.hpp>

#include "render/picture_panels.hpp"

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
      if (v.verdict == Verdict::Undecided && a.unresolved) label += ", unresolved: the proofs still disagree here";
      stops.push_back({a.sample, label});
    }
    if (count < n)
      stops.front().label +=
          " (" + std::to_string(count) + " of " + std::to_string(n) + " arcs shown)";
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
  std::string out = "<svg id=\"unresolved-bar\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + svg_number(width) +
                    "\" height=\"" + svg_number(height + 14) + "\" font-family=\"sans-serif\" font-size=\"10\">";
  out += "<rect x=\"0\" y=\"0\" width=\"" + svg_number(width) + "\" height=\"" + svg_number(height) +
         "\" fill=\"#e8e8e8\"/>";
  for (const auto& [lo, hi] : ranges) {
    out += "<rect class=\"unresolved\" x=\"" + svg_number(lo / (2 * M_PI) * width) + "\" y=\"0\" width=\"" +
           svg_number(std::max(1.0, (hi - lo) / (2 * M_PI) * width)) + "\" height=\"" + svg_number(height) +
           "\" fill=\"#e0c000\"/>";
  }
  for (int deg = 0; deg <= 360; deg += 90) {
    const char* anchor = deg == 0 ? "start" : deg == 360 ? "end" : "middle";
    out += "<text x=\"" + svg_number(deg / 360.0 * width) + "\" y=\"" + svg_number(height + 11) +
           "\" text-anchor=\"" + anchor + "\">" + std::to_string(deg) + "\xC2\xB0</text>";
  }
  return out + "</svg>";
}

std::string facts_table(const Scene& scene, const VerifyReport& v) {
  std::vector<std::pair<std::string, std::string>> rows;
  rows.push_back(
      {"mode", v.mode == VerifyMode::Certified
                   ? "certified (proof over every orientation)"
                   : "sampled (the paper's Prop. 2 at samples; proves nothing between them)"});
  rows.push_back({"threshold d", v.threshold ? number(to_double(*v.threshold)) : "infinity"});
  rows.push_back({"robots", std::to_string(scene.robots.size())});
  rows.push_back({"arcs", std::to_string(v.arcs)});
  rows.push_back({"seconds", number(v.seconds)});
  if (v.verdict == Verdict::Caged || v.verdict == Verdict::Immobilized) {
    rows.push_back({"orientations reached", v.full_turn ? "every orientation (full turn)"
                                                        : "within [" + degrees(v.orientation_min) +
                                                              ", " + degrees(v.orientation_max) +
                                                              "] (rigorous outer bound)"});
    if (v.verdict == Verdict::Immobilized) {
      rows.push_back({"largest displacement", "none: the touching robots leave the object no motion at all"});
    } else {
      rows.push_back({"largest displacement", "between " + number(v.max_displacement_lower) + " and " +
                                                  number(v.max_displacement_upper)});
    }
  }
  if (v.verdict == Verdict::Undecided) {
    const std::string arcs = unresolved_text(v);
    rows.push_back({"unresolved orientations",
                    arcs.empty() ? "not known (the run stopped before its last arc graph was searched)" : arcs});
  }
  if (v.verdict == Verdict::Escapes && v.witness) {
    rows.push_back({"escape witness", std::to_string(v.witness->poses.size()) +
                                          " poses, checked by the independent validator"});
  }
  if (v.verdict == Verdict::Undecided) rows.push_back({"finest arc", degrees(v.finest_arc)});
  if (!v.reason.empty()) rows.push_back({"note", v.reason});
  std::string out = "<table class=\"facts\">\n";
  for (const auto& [k, value] : rows)
    out += "<tr><th>" + xml_escaped(k) + "</th><td>" + xml_escaped(value) + "</td></tr>\n";
  return out + "</table>\n";
}

// Caged: the reachable orientations as outlines of the object at both ends of the range, drawn
// behind the robots (a filled copy over a robot looked like a penetration).
std::string orientation_limits_svg(const SvgPanel& panel, const WorldGeometry& world, const VerifyReport& v) {
  if (v.verdict != Verdict::Caged || v.full_turn) return {};
  std::string out = "<g class=\"orientation-limits\">";
  for (double t : {v.orientation_min, v.orientation_max}) {
    out += "<path d=\"" + panel.path_data(world.object) + "\" transform=\"" +
           object_transform(panel, world, world.reference, t) +
           "\" fill=\"none\" fill-rule=\"evenodd\" stroke=\"#8a5a12\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>";
  }
  return out + "</g>\n";
}

// Caged: the displacement bounds as circles about the start, above the object.
std::string displacement_svg(const SvgPanel& panel, const WorldGeometry& world, const VerifyReport& v) {
  if (v.verdict != Verdict::Caged) return {};
  std::string out = "<g class=\"cage-evidence\">";
  out += panel.circle(world.reference, v.max_displacement_upper,
                      "fill=\"none\" stroke=\"#1e7b1e\" stroke-width=\"1.5\"");
  if (v.max_displacement_lower > 0) {
    out += panel.circle(world.reference, v.max_displacement_lower,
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

const char* kStyle = R"(
body { font-family: sans-serif; margin: 16px; color: #222; }
h1 { font-size: 20px; margin: 0 0 8px 0; }
.verdict { font-size: 22px; font-weight: bold; padding: 4px 10px; display: inline-block; border-radius: 4px; }
.verdict.caged, .verdict.immobilized { background: #cdeccd; }
.verdict.escapes { background: #f6c9c9; }
.verdict.undecided, .verdict.invalid { background: #f4ecb0; }
table.facts { border-collapse: collapse; margin: 8px 0; }
table.facts th { text-align: left; padding: 2px 12px 2px 0; font-weight: normal; color: #555; }
.views { display: flex; gap: 12px; flex-wrap: wrap; }
.views figure { margin: 0; max-width: 460px; }
.views figcaption { font-size: 12px; color: #444; }
.controls { margin: 8px 0; }
#theta-slider { width: 600px; }
#slice-label, #slice-summary, #witness-label { font-size: 13px; }
)";

// The page's behaviour: the slider shows one slice and turns the object; Play animates the
// witness by interpolating its poses (linear in position and angle, as the validator checks).
const char* kScript = R"(
(function () {
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const slider = document.getElementById('theta-slider');
  const label = document.getElementById('slice-label');
  const summary = document.getElementById('slice-summary');
  const slicesSvg = document.getElementById('slices');
  const object = document.getElementById('object');
  const w = data.world;
  function px(x, y) { return [w.left + (x - w.xmin) * w.scale, w.top + (w.ymax - y) * w.scale]; }
  function place(x, y, theta) {
    const r = px(w.ref[0], w.ref[1]);
    const p = px(x, y);
    object.setAttribute('transform', 'translate(' + (p[0] - r[0]) + ' ' + (p[1] - r[1]) + ') rotate(' +
      (-theta * 180 / Math.PI) + ' ' + r[0] + ' ' + r[1] + ')');
  }
  // One slice view at a time: `id` shown, `shown` recorded on the panel (the tests read it).
  function display(id, shown, text, what) {
    for (const g of slicesSvg.querySelectorAll('g.slice-view')) g.style.display = 'none';
    document.getElementById(id).style.display = '';
    slicesSvg.setAttribute('data-shown', shown);
    label.textContent = text;
    summary.textContent = what;
  }
  function show(k) {
    const stop = data.stops[k];
    display('slice-' + k, String(k), '\u03b8 = ' + stop.degrees.toFixed(3) + '\u00b0: ' + stop.label, stop.summary);
    place(w.ref[0], w.ref[1], stop.theta);
  }
  slider.addEventListener('input', function () { stopAnimation(); show(Number(slider.value)); });
  let playing = false, started = 0, offset = 0, frame = 0;
  const poses = data.witness || [];
  const timeSlider = document.getElementById('witness-time');
  const playButton = document.getElementById('play');
  const witnessLabel = document.getElementById('witness-label');
  // Leg durations in proportion to the distance travelled by the object's farthest point.
  const legs = [];
  let total = 0;
  for (let i = 0; i + 1 < poses.length; ++i) {
    const a = poses[i], b = poses[i + 1];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1]) + w.rho * Math.abs(b[2] - a[2]) + 1e-12;
    legs.push(len);
    total += len;
  }
  function poseAt(s) {
    let t = s * total;
    for (let i = 0; i < legs.length; ++i) {
      if (t <= legs[i] || i + 1 === legs.length) {
        const u = Math.min(1, Math.max(0, t / legs[i]));
        const a = poses[i], b = poses[i + 1];
        return [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), i];
      }
      t -= legs[i];
    }
    return poses[0].concat([0]);
  }
  const witnessSlices = data.witness_slices || [];
  function followSlice(theta) {
    if (!witnessSlices.length) return;
    let best = 0, gap = Infinity;
    for (let k = 0; k < witnessSlices.length; ++k) {
      const d = Math.abs(witnessSlices[k].theta - theta);
      if (d < gap) { gap = d; best = k; }
    }
    display('witness-slice-' + best, 'w' + best, '\u03b8 = ' + (witnessSlices[best].theta * 180 / Math.PI).toFixed(3) +
      '\u00b0: the slice at the witness\'s orientation nearest its current one', witnessSlices[best].summary);
  }
  function showPose(s) {
    const p = poseAt(s);
    place(p[0], p[1], p[2]);
    followSlice(p[2]);
    witnessLabel.textContent = 'leg ' + (p[3] + 1) + ' of ' + legs.length + ', \u03b8 = ' +
      (p[2] * 180 / Math.PI).toFixed(2) + '\u00b0';
    if (timeSlider) timeSlider.value = String(Math.round(s * 1000));
  }
  function tick(now) {
    if (!playing) return;
    const s = Math.min(1, offset + (now - started) / data.animation_ms);
    showPose(s);
    if (s >= 1) { playing = false; playButton.textContent = 'Play'; offset = 0; return; }
    frame = requestAnimationFrame(tick);
  }
  function stopAnimation() {
    if (!playButton || !playing) return;
    playing = false;
    cancelAnimationFrame(frame);
    playButton.textContent = 'Play';
    offset = Number(timeSlider.value) / 1000;
  }
  if (playButton && poses.length > 1) {
    playButton.addEventListener('click', function () {
      if (playing) { stopAnimation(); return; }
      playing = true;
      playButton.textContent = 'Pause';
      if (offset >= 1) offset = 0;
      started = performance.now();
      frame = requestAnimationFrame(tick);
    });
    timeSlider.addEventListener('input', function () {
      stopAnimation();
      offset = Number(timeSlider.value) / 1000;
      showPose(offset);
    });
  }
  show(Number(slider.value));
})();
)";

}  // namespace

std::string html_report(const Scene& scene, const VerifyReport& v, const DecentralReport& d,
                        const HtmlReportOptions& options) {
  const std::vector<SliderStop> stops = slider_stops(v, options.max_slices);
  std::vector<SliceDrawing> slices;
  slices.reserve(stops.size());
  for (const SliderStop& s : stops)
    slices.push_back(draw_slice(scene, s.rotation, options.disc_vertices));
  const EscapeWitness* witness = v.verdict == Verdict::Escapes && v.witness ? &*v.witness : nullptr;
  // The slice panel follows the witness animation: slices at the witness's own (exact) pose
  // rotations, distinct ones, at most kWitnessSlices of them evenly chosen; the animation shows
  // the one nearest the current angle.
  constexpr std::size_t kWitnessSlices = 24;
  std::vector<std::size_t> witness_poses;
  if (witness) {
    std::vector<std::size_t> distinct;
    for (std::size_t i = 0; i < witness->poses.size(); ++i) {
      if (distinct.empty() || witness->poses[i].theta != witness->poses[distinct.back()].theta) distinct.push_back(i);
    }
    const std::size_t count = std::min(distinct.size(), kWitnessSlices);
    for (std::size_t k = 0; k < count; ++k) witness_poses.push_back(distinct[k * distinct.size() / count]);
  }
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
  const double panel_size = kSide + 2 * kMargin;
  const std::string svg_open = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                               svg_number(panel_size) + "\" height=\"" + svg_number(panel_size) +
                               "\" font-family=\"sans-serif\"";

  std::string world_svg = svg_open + " id=\"world\">\n<defs>" + world_panel.clip_definition("world-clip") +
                          "</defs>\n<g clip-path=\"url(#world-clip)\">\n" +
                          orientation_limits_svg(world_panel, world, v) + world_fixed_svg(world_panel, world);
  if (witness) world_svg += witness_path_svg(world_panel, *witness);
  world_svg += object_svg(world_panel, world, "", "object");
  world_svg += displacement_svg(world_panel, world, v);
  world_svg += "</g>\n" + world_panel.frame() + world_panel.scale_bar() + "</svg>\n";

  std::string slices_svg = svg_open + " id=\"slices\" data-shown=\"0\">\n<defs>" +
                           slice_panel.clip_definition("slice-clip") + "</defs>\n";
  json stop_data = json::array();
  const double inset = kSide / 3;
  const auto inset_of = [&](const SliceDrawing& drawing, const std::string& clip) {
    return start_inset_svg(slice_panel, drawing, scene, threshold_shown, kMargin + kSide - inset - 6, kMargin + 6, inset,
                           clip);
  };
  // One view per slice, hidden but the first; its start-component inset clipped on its own.
  const auto slice_view = [&](const std::string& classes, const std::string& id, bool hidden,
                              const SliceDrawing& drawing, const std::string& inset_clip) {
    return "<g class=\"" + classes + "\" id=\"" + id + "\"" + (hidden ? " style=\"display:none\"" : "") + ">\n" +
           slice_svg(slice_panel, drawing, scene, threshold_shown, "slice-clip") + inset_of(drawing, inset_clip) +
           "</g>\n";
  };
  for (std::size_t k = 0; k < slices.size(); ++k) {
    slices_svg += slice_view("slice-view", "slice-" + std::to_string(k), k != 0, slices[k],
                             "inset-clip-" + std::to_string(k));
    const double theta = stops[k].rotation.angle_estimate();
    stop_data.push_back({{"theta", theta},
                         {"degrees", theta * 180 / M_PI},
                         {"label", stops[k].label},
                         {"summary", slice_summary(slices[k])}});
  }
  json witness_stop_data = json::array();
  for (std::size_t k = 0; k < witness_slices.size(); ++k) {
    slices_svg += slice_view("slice-view witness-slice", "witness-slice-" + std::to_string(k), true, witness_slices[k],
                             "inset-clip-w" + std::to_string(k));
    const double theta = witness->poses[witness_poses[k]].theta;
    witness_stop_data.push_back({{"theta", theta}, {"summary", slice_summary(witness_slices[k])}});
  }
  slices_svg += slice_panel.frame() + slice_panel.scale_bar() + "</svg>\n";

  json data{{"stops", stop_data},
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
    data["witness_slices"] = witness_stop_data;
  }

  const std::string title = options.scene_label.empty()
                                ? (scene.name.empty() ? scene.source : scene.name)
                                : options.scene_label;
  const std::string verdict = verdict_name(v.verdict);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>cagecheck: " +
      xml_escaped(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + xml_escaped(title) + "</h1>\n";
  html += "<p>Verdict: <span id=\"verdict\" class=\"verdict " + verdict + "\">" + verdict +
          "</span></p>\n";
  html += facts_table(scene, v);
  html += "<div class=\"views\">\n<figure>" + world_svg +
          "<figcaption>World: robots (numbered), obstacles, the object";
  if (witness) html += "; dashed red: the reference point's escape path";
  if (v.verdict == Verdict::Caged || v.verdict == Verdict::Immobilized) {
    if (v.verdict == Verdict::Caged) {
      html +=
          "; green circles: upper (solid) and lower (dashed) bounds on how far the reference point "
          "can move";
      if (!v.full_turn) {
        html += "; dashed brown outlines, behind the robots: the object turned to both ends of its reachable "
                "orientations about its start (where it may turn, not where it may go)";
      }
    } else {
      html += "; immobilized: the object cannot move at all";
    }
  }
  html +=
      ".</figcaption></figure>\n<figure>" + slices_svg +
      "<figcaption>Slice of the reference point's free space at the slider's orientation; robots "
      "as inscribed " +
      std::to_string(options.disc_vertices) +
      "-gons. Green: proven bounded within d; red: proven "
      "unbounded or reaching past d; yellow: not decided at this resolution; grey: C-obstacles; "
      "dashed purple: threshold circle.</figcaption></figure>\n</div>\n";
  html +=
      "<div class=\"controls\"><label for=\"theta-slider\">orientation</label> <input "
      "type=\"range\" id=\"theta-slider\" min=\"0\" max=\"" +
      std::to_string(slices.size() - 1) +
      "\" value=\"0\" step=\"1\"><br><span id=\"slice-label\"></span><br><span "
      "id=\"slice-summary\"></span></div>\n";
  if (v.verdict == Verdict::Undecided) {
    const std::string bar = unresolved_bar(v);
    html += bar.empty() ? "<p id=\"unresolved\">Unresolved orientations: not known (the run stopped before its last "
                          "arc graph was searched).</p>\n"
                        : "<p id=\"unresolved\">Unresolved orientations (yellow): the outer bound lets the object "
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
  html +=
      "<h2>Decentralized test (the paper's section 5)</h2>\n<p id=\"decentral-verdict\">Team "
      "verdict: <b>" +
      std::string(d.closed ? "closed" : "open") + "</b> (" +
      (d.variant == DecentralVariant::Sampled
           ? "sampled every " + number(d.dtheta_degrees) + "\xC2\xB0"
           : std::string("min-width rule")) +
      "). Each row is a neighbour pair in polar order; red marks the orientations where the pair's "
      "C-obstacles do not meet.</p>\n";
  html += strip_chart(d);
  html += "<script type=\"application/json\" id=\"report-data\">" + data.dump() + "</script>\n";
  html += std::string("<script>") + kScript + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace cagecheck
