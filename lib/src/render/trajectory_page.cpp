// `verify-trajectory --report` (docs/simulation.md): a trajectory's verdicts as one page. The
// strip is the page's main figure; the facts repeat the text report's figures.
#include <cagecheck/render/trajectory_page.hpp>

#include "render/report_assets.hpp"
#include "render/report_sections.hpp"
#include "render/svg_canvas.hpp"

#include <cagecheck/render/quality_pictures.hpp>

namespace cagecheck {
namespace {

using namespace detail;

std::string percent(double part, double whole) {
  return whole > 0 ? short_number(100 * part / whole) + "%" : std::string("-");
}

std::string frame_list(const std::vector<std::size_t>& frames) {
  if (frames.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < frames.size() && i < 20; ++i)
    s += (i ? ", " : "") + std::to_string(frames[i]);
  if (frames.size() > 20) s += ", \xE2\x80\xA6 (" + std::to_string(frames.size()) + " in all)";
  return s;
}

FactRows summary_rows(const Trajectory& t, const TrajectoryCheck& c) {
  FactRows rows{{"frames", std::to_string(t.frames.size())}};
  rows.push_back({"closure first proven",
                  c.first_caged ? "frame " + std::to_string(*c.first_caged) +
                                      " (t = " + short_number(t.frames[*c.first_caged].time) + ")"
                                : "never"});
  rows.push_back({"later frames lost (proven escape)", frame_list(c.lost)});
  rows.push_back({"later frames not proven", frame_list(c.unproven)});
  rows.push_back({"controllers acted closed, not proven", frame_list(c.claimed_not_proven)});
  if (c.continuous) {
    rows.push_back({"caged throughout, share of time",
                    percent(c.time_proven, c.time_total) + " of the trajectory, " +
                        percent(c.time_proven, c.time_after_first) +
                        " after closure was first proven"});
    rows.push_back({"intervals not proven after it", frame_list(c.intervals_not_proven)});
  }
  rows.push_back(
      {"holds", c.holds() ? "yes: proven at the first frame and every later one" : "no"});
  return rows;
}

// The intervals after the first proof that are not proven: the drift against what a short
// bisection proved.
std::string unproven_table(const std::vector<FrameVerdict>& verdicts, const TrajectoryCheck& c) {
  if (c.intervals_not_proven.empty()) return {};
  std::string html =
      "<table class=\"intervals\" id=\"unproven-intervals\"><tr><th>interval</th><th>drift</th>"
      "<th>margin proven at frame k</th></tr>\n";
  std::size_t shown = 0;
  for (std::size_t k : c.intervals_not_proven) {
    if (k >= verdicts.size() || !verdicts[k].interval) continue;
    if (++shown > 50) break;
    const IntervalCheck& i = *verdicts[k].interval;
    html += "<tr><td>" + std::to_string(k) + " \xE2\x80\x93 " + std::to_string(k + 1) +
            "</td><td>" + short_number(to_double(i.drift)) + "</td><td>" +
            (i.verdict == IntervalVerdict::Lost ? std::string("lost")
             : i.margin_lower                   ? short_number(to_double(*i.margin_lower))
                                                : std::string("-")) +
            "</td></tr>\n";
  }
  return html + "</table>\n";
}

std::string frame_figure(const Trajectory& t, const std::vector<FrameVerdict>& verdicts,
                         std::size_t k, const std::string& what) {
  PictureOptions o;
  o.panel_pixels = 360;
  o.disc_vertices = 64;
  o.id_prefix = "frame-" + std::to_string(k) + "-";
  o.caption = {what + ": frame " + std::to_string(k) + " (t = " + short_number(t.frames[k].time) +
               "), verdict " + verdict_name(verdicts[k].verdict)};
  return figure_html(render_svg(t.frames[k].scene, identity_rotation(), o),
                     "frame-" + std::to_string(k), what + ".");
}

}  // namespace

std::string trajectory_report_html(const std::string& label, const Trajectory& t,
                                   const std::vector<FrameVerdict>& verdicts,
                                   const TrajectoryCheck& c) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>cagecheck: " +
      xml_escaped(label) + "</title>\n<style>" + kReportStyle + "</style>\n</head>\n<body>\n";
  html += "<h1>" + xml_escaped(label) + "</h1>\n";
  html += facts_html(summary_rows(t, c), "trajectory-facts");
  html +=
      "<h2>Frames and intervals over time</h2>\n<p>Top row, each frame's verdict: green caged "
      "(or immobilized), red escapes (or invalid), yellow undecided. Bottom row, each interval "
      "between frames: green caged throughout (the frame with every radius reduced by the "
      "robots' drift until the next frame is proven caged), yellow not proven, red lost, grey not "
      "checked (without <code>--continuous</code>).</p>\n" +
      trajectory_strip_svg(t, verdicts, c);
  html += unproven_table(verdicts, c);
  if (c.first_caged && *c.first_caged < t.frames.size())
    html += frame_figure(t, verdicts, *c.first_caged, "Where closure is first proven");
  if (!t.frames.empty() && (!c.first_caged || *c.first_caged + 1 < t.frames.size()))
    html += frame_figure(t, verdicts, t.frames.size() - 1, "The last frame");
  return html + "</body>\n</html>\n";
}

}  // namespace cagecheck
