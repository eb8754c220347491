// The quality sections of `report` (docs/rendering.md, "Pictures of a cage's quality") and the
// pieces every page shares. What each bound proves is said beside it, in the words of
// docs/theory.md.
#include "render/report_sections.hpp"

#include "render/svg_canvas.hpp"

#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/render/quality_pictures.hpp>
#include <cagecheck/render/region_picture.hpp>

#include <cmath>
#include <cstdio>

namespace cagecheck::detail {
namespace {

std::string point_text(const Point2& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.4g, %.4g)", to_double(p.x), to_double(p.y));
  return b;
}

// The pictures are narrower on the page than `render`'s.
PictureOptions page_picture(const std::string& id_prefix) {
  PictureOptions o;
  o.panel_pixels = 360;
  o.disc_vertices = 64;
  o.id_prefix = id_prefix;
  return o;
}

std::string bracket_text(const std::optional<Rational>& lo, const std::optional<Rational>& hi) {
  if (!lo) return "not proven";
  std::string s = "at least " + exact_text(*lo);
  if (hi) {
    s += ", at most " + exact_text(*hi);
    if (*hi > 0) s += " (" + short_number(100 * to_double((*hi - *lo) / *hi)) + "% wide)";
  } else {
    s += "; no breaking perturbation found";
  }
  return s;
}

std::string robot_text(const RobotMargin& m) {
  std::string s = m.without == Verdict::Escapes ? "essential (without it the object escapes)"
                  : proves_closure(m.without)   ? "dispensable (caged without it)"
                                                : "not decided without it";
  if (m.lower) s += "; its own margin " + bracket_text(m.lower, m.upper);
  return s;
}

void margin_rows(const MarginReport& r, FactRows& rows) {
  if (r.lower) {
    rows.push_back({"robustness margin", bracket_text(r.lower, r.upper)});
    rows.push_back({"what the lower bound proves",
                    "every robot may move in any way that keeps its centre within " +
                        short_number(to_double(*r.lower)) + " of its place in the file" +
                        (r.obstacles ? ", every obstacle point likewise," : "") +
                        " and the object stays caged"});
  }
  if (r.breaking && r.upper) {
    rows.push_back({"breaking perturbation", "robots moved by at most " +
                                                 short_number(to_double(*r.upper)) +
                                                 ": the object escapes (validated witness)"});
  }
  if (r.critical) {
    char b[160];
    std::snprintf(b, sizeof b, "%.2f\xC2\xB0, squeezing past %s (gap %.3g, floating point)",
                  r.critical->theta * 180 / M_PI, r.critical->element.c_str(),
                  r.critical->clearance);
    rows.push_back({"critical orientation", b});
  }
  for (const RobotMargin& m : r.robots)
    rows.push_back({"robots[" + std::to_string(m.robot) + "]", robot_text(m)});
  if (r.clearance) {
    const EscapeClearance& c = *r.clearance;
    std::string s = "every radius grown by " + exact_text(c.lower) + " still escapes";
    if (c.upper)
      s +=
          "; grown by " + exact_text(*c.upper) + " the verdict is " + verdict_name(c.upper_verdict);
    rows.push_back({"escape clearance", s});
  }
}

}  // namespace

std::string facts_html(const FactRows& rows, const std::string& id) {
  std::string out = "<table class=\"facts\"" + (id.empty() ? "" : " id=\"" + id + "\"") + ">\n";
  for (const auto& [k, value] : rows)
    out += "<tr><th>" + xml_escaped(k) + "</th><td>" + xml_escaped(value) + "</td></tr>\n";
  return out + "</table>\n";
}

std::string figure_html(const std::string& svg, const std::string& id, const std::string& caption) {
  if (svg.empty()) return {};
  std::string body = svg;
  if (body.rfind("<?xml", 0) == 0) body.erase(0, body.find('\n') + 1);
  return "<figure class=\"quality\" id=\"" + id + "\">" + body + "<figcaption>" +
         xml_escaped(caption) + "</figcaption></figure>\n";
}

std::string exact_text(const Rational& value) {
  // Exact text long enough to bury the figure (an energy's bound) is left to the JSON report.
  const std::string exact = to_string(value);
  return short_number(to_double(value)) + (exact.size() <= 24 ? " (exact " + exact + ")" : "");
}

std::string margin_section(const Scene& scene, const MarginReport& r) {
  FactRows rows{{"verdict of the scene", verdict_name(r.verdict)}};
  margin_rows(r, rows);
  if (!r.note.empty()) rows.push_back({"note", r.note});
  rows.push_back(
      {"verifies", std::to_string(r.verifies) + " in " + short_number(r.seconds) + " s"});
  std::string html =
      "<h2>Robustness margin</h2>\n<p>How far the robots may drift before the object gets out: "
      "the scene with every radius reduced by the lower bound is proven caged; a perturbation "
      "moving every robot by at most the upper bound is proven to let it escape.</p>\n" +
      facts_html(rows, "margin-facts");
  html += figure_html(margin_lower_svg(scene, r, page_picture("margin-lower-")), "margin-lower",
                      "The scene shrunk by the lower bound, proven caged.");
  html += figure_html(margin_breaking_svg(scene, r, page_picture("margin-breaking-")),
                      "margin-breaking", "The breaking perturbation and its validated escape.");
  html += figure_html(escape_clearance_svg(scene, r, page_picture("margin-clearance-")),
                      "margin-clearance",
                      "Every robot grown by the clearance's lower bound: still an escape.");
  return html;
}

std::string energy_section(const Scene& scene, const EnergyReport& r) {
  const Rational& g_lo = r.gravity_lower;
  const Rational& g_hi = r.gravity_upper;
  FactRows rows{{"verdict of the scene", verdict_name(r.verdict)},
                {"center of mass", point_text(r.center_of_mass)}};
  if (r.infinite) {
    rows.push_back({"escape energy", "infinite: the object is caged, no energy gets it out"});
  } else if (r.zero) {
    rows.push_back({"escape energy", "zero: an escape that never rises above the start"});
  } else {
    const auto height = [](const std::optional<Rational>& e, const Rational& g) {
      return e ? short_number(to_double(*e / g)) : std::string("not proven");
    };
    rows.push_back({"escape height",
                    "at least " + height(r.lower, g_hi) + ", at most " + height(r.upper, g_lo)});
    if (r.lower) rows.push_back({"energy per unit mass, lower", exact_text(*r.lower)});
    if (r.upper) rows.push_back({"energy per unit mass, upper", exact_text(*r.upper)});
  }
  if (!r.note.empty()) rows.push_back({"note", r.note});
  rows.push_back(
      {"verifies", std::to_string(r.verifies) + " in " + short_number(r.seconds) + " s"});
  return "<h2>Escape energy</h2>\n<p>The least rise of the centre of mass against gravity over "
         "every escape: below the lower bound the object is proven caged; the upper bound is the "
         "highest pose of a validated escape.</p>\n" +
         facts_html(rows, "energy-facts") +
         figure_html(energy_escape_svg(scene, r, page_picture("energy-")), "energy-escape",
                     "The escape giving the upper bound; its highest pose outlined.");
}

std::string region_section(const Scene& scene, const RegionReport& r) {
  const std::string k = std::to_string(r.robot);
  FactRows rows;
  for (const RegionClass kind :
       {RegionClass::Caged, RegionClass::Escapes, RegionClass::Overlaps, RegionClass::Undecided})
    rows.push_back({std::string(region_class_name(kind)) + " area", short_number(r.area(kind))});
  rows.push_back({"beyond the default box",
                  std::string(verdict_name(r.without)) + ", as without robots[" + k + "]"});
  rows.push_back({"resolution", exact_or_number_text(r.resolution)});
  if (const auto& d = r.decentral) {
    rows.push_back({"decentralized test closed", "area " + short_number(d->closed_area)});
    rows.push_back({"its false closures", "area " + short_number(d->false_closure_area)});
    rows.push_back({"its missed closures", "area " + short_number(d->missed_closure_area)});
  }
  if (!r.note.empty()) rows.push_back({"note", r.note});
  rows.push_back(
      {"verifies", std::to_string(r.verifies) + " in " + short_number(r.seconds) + " s"});
  return "<h2>Caging region of robots[" + k + "]</h2>\n<p>Where robots[" + k +
         "] may stand, the others where the file puts them, for the object to stay caged: each "
         "cell is proven for every centre in it.</p>\n" +
         facts_html(rows, "region-facts-" + k) +
         figure_html(region_svg(scene, r, "region-" + k + "-"), "region-" + k,
                     "The caging region of robots[" + k +
                         "]: green caged, red escapes, grey "
                         "overlaps, yellow undecided.");
}

}  // namespace cagecheck::detail
