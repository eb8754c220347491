// Pictures of a cage's quality (docs/rendering.md): the margin's and the energy's evidence drawn
// with render_svg's two panels, and a trajectory's strip over time. Doubles only, for drawing;
// every number in a caption comes from the exact report.
#include <cagecheck/render/quality_pictures.hpp>

#include <cagecheck/geometry/number_text.hpp>

#include "render/svg_canvas.hpp"

#include <algorithm>
#include <cmath>

namespace cagecheck {
namespace {

using detail::short_number;
using detail::svg_number;
using detail::xml_escaped;

const char* frame_colour(Verdict v) {
  if (proves_closure(v)) return "#3a9a3a";
  return v == Verdict::Undecided ? "#e0c000" : "#d04040";
}

const char* interval_colour(const std::optional<IntervalCheck>& interval) {
  if (!interval) return "#d8d8d8";
  switch (interval->verdict) {
    case IntervalVerdict::CagedThroughout:
      return "#3a9a3a";
    case IntervalVerdict::NotProven:
      return "#e0c000";
    case IntervalVerdict::Lost:
      return "#d04040";
  }
  return "#d8d8d8";
}

}  // namespace

std::string margin_lower_svg(const Scene& scene, const MarginReport& report, PictureOptions base) {
  if (!report.lower) return {};
  base.caption = {"margin at least " + short_number(to_double(*report.lower)) + " (exact " +
                      to_string(*report.lower) + "): every robot radius reduced by it" +
                      (report.obstacles ? " and every obstacle eroded by it" : "") +
                      " (drawn), the object is proven caged",
                  "dashed circles: the robots as the file has them; verdict of the shrunk scene: " +
                      std::string(verdict_name(report.lower_proof.verdict))};
  Shrink what;
  what.obstacles = report.obstacles;
  base.outlines = scene.robots;
  return render_svg(shrunk_scene(scene, *report.lower, what), identity_rotation(), base);
}

std::string margin_breaking_svg(const Scene& scene, const MarginReport& report,
                                PictureOptions base) {
  if (!report.breaking || !report.upper) return {};
  base.outlines = scene.robots;
  base.caption = {"a breaking perturbation: robots moved by at most " +
                      short_number(to_double(*report.upper)) + " (exact " +
                      to_string(*report.upper) + ")",
                  "dashed circles: the robots as the file has them; the object escapes along the "
                  "dashed path (validated)"};
  base.witness = report.witness;
  return render_svg(*report.breaking, identity_rotation(), base);
}

std::string escape_clearance_svg(const Scene& scene, const MarginReport& report,
                                 PictureOptions base) {
  if (!report.clearance) return {};
  const EscapeClearance& c = *report.clearance;
  base.caption = {"every robot radius grown by " + short_number(to_double(c.lower)) + " (exact " +
                      to_string(c.lower) + "): the object still escapes",
                  "along the dashed path (validated)"};
  base.witness = c.witness;
  base.outlines = scene.robots;
  return render_svg(grown_robots(scene, c.lower), identity_rotation(), base);
}

std::string energy_escape_svg(const Scene& scene, const EnergyReport& report, PictureOptions base) {
  if (!report.witness || !report.upper) return {};
  base.caption = {
      "the escape whose highest pose gives the upper bound (pose " + number_text(report.peak) + ")",
      "reference point moved to the center of mass"};
  base.witness = report.witness;
  base.highlight_pose = report.peak;
  // The rise as a height: energy per unit mass over |g| (drawing only).
  const double g = std::sqrt(to_double(report.gravity_lower) * to_double(report.gravity_upper));
  base.highlight_label = "highest pose: rise " + short_number(to_double(*report.upper) / g);
  return render_svg(centered_on_mass(scene), identity_rotation(), base);
}

std::string trajectory_strip_svg(const Trajectory& trajectory,
                                 const std::vector<FrameVerdict>& verdicts,
                                 const TrajectoryCheck& check) {
  const double label = 90, width = 720, row = 18;
  const std::size_t n = std::min(trajectory.frames.size(), verdicts.size());
  std::string out = "<svg id=\"trajectory-strip\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    svg_number(label + width + 20) + "\" height=\"" + svg_number(3 * row + 34) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  if (n == 0) return out + "</svg>\n";
  const double t0 = trajectory.frames.front().time, t1 = trajectory.frames[n - 1].time;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  const auto x = [&](double t) { return label + (t - t0) / span * width; };
  out += "<text x=\"0\" y=\"13\">frames</text><text x=\"0\" y=\"" + svg_number(row + 13) +
         "\">intervals</text>\n";
  const double tick = std::max(1.5, std::min(6.0, width / static_cast<double>(n) * 0.6));
  for (std::size_t k = 0; k < n; ++k) {
    const double t = trajectory.frames[k].time;
    out += "<rect class=\"frame\" data-frame=\"" + std::to_string(k) + "\" data-verdict=\"" +
           verdict_name(verdicts[k].verdict) + "\" x=\"" + svg_number(x(t) - tick / 2) +
           "\" y=\"2\" width=\"" + svg_number(tick) + "\" height=\"" + svg_number(row - 4) +
           "\" fill=\"" + frame_colour(verdicts[k].verdict) + "\"/>";
    if (k + 1 < n) {
      const std::optional<IntervalCheck>& i = verdicts[k].interval;
      out += "<rect class=\"interval\" data-frame=\"" + std::to_string(k) + "\" data-verdict=\"" +
             (i ? interval_verdict_name(i->verdict) : "not checked") + "\" x=\"" +
             svg_number(x(t)) + "\" y=\"" + svg_number(row + 2) + "\" width=\"" +
             svg_number(std::max(0.5, x(trajectory.frames[k + 1].time) - x(t))) + "\" height=\"" +
             svg_number(row - 4) + "\" fill=\"" + interval_colour(i) + "\"/>";
    }
    out += "\n";
  }
  if (check.first_caged && *check.first_caged < n) {
    const double at = x(trajectory.frames[*check.first_caged].time);
    out += "<line x1=\"" + svg_number(at) + "\" y1=\"0\" x2=\"" + svg_number(at) + "\" y2=\"" +
           svg_number(2 * row + 2) +
           "\" stroke=\"#1e4b8a\" stroke-width=\"1.5\" stroke-dasharray=\"3 2\"/><text x=\"" +
           svg_number(std::min(at + 3, label + width - 120)) + "\" y=\"" +
           svg_number(2 * row + 14) + "\" fill=\"#1e4b8a\">first proven: frame " +
           std::to_string(*check.first_caged) + "</text>\n";
  }
  for (int q = 0; q <= 4; ++q) {
    const double t = t0 + span * q / 4.0;
    out += "<text x=\"" + svg_number(x(t)) + "\" y=\"" + svg_number(3 * row + 28) +
           "\" text-anchor=\"" +
           (q == 0   ? "start"
            : q == 4 ? "end"
                     : "middle") +
           "\">t = " + xml_escaped(short_number(t)) + "</text>";
  }
  return out + "\n</svg>\n";
}

}  // namespace cagecheck
