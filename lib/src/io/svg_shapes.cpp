// SVG 1.1's basic shapes (section 9) as path data with the same geometry, read exactly: a
// rectangle with rounded corners has quarter-ellipse arcs, an ellipse two half arcs.
#include "io/svg_shapes.hpp"

#include <cagecheck/io/svg_path.hpp>

#include <cctype>

namespace cagecheck::detail {
namespace {

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

// A length without a unit or in px (user units); percentages and other units are refused.
std::variant<Rational, std::string> length(std::string text, const char* name) {
  text = trimmed(text);
  if (text.size() > 2 && text.compare(text.size() - 2, 2, "px") == 0) text.resize(text.size() - 2);
  const ParsedNumber n = parse_exact_number(text);
  if (!n.value)
    return std::string(name) + "=\"" + text + "\" is not a number in user units (" + n.problem +
           ")";
  return *n.value;
}

std::variant<CurvedRegion, std::string> parsed_path(const std::string& data) {
  auto r = parse_svg_path(data);
  if (auto* p = std::get_if<SvgPathProblem>(&r))
    return p->message + " (at character " + std::to_string(p->offset + 1) + " of the path data)";
  return std::get<CurvedRegion>(r);
}

std::string t(const Rational& v) {
  return to_exact_text(v);
}

std::variant<CurvedRegion, std::string> rect_region(const pugi::xml_node& n) {
  Rational v[6];
  const char* names[] = {"x", "y", "width", "height", "rx", "ry"};
  for (int i = 0; i < 6; ++i) {
    const bool optional_radius = i >= 4;
    auto r = number_attribute(n, names[i], i < 2 ? std::optional<Rational>(0) : std::nullopt);
    if (auto* p = std::get_if<std::string>(&r)) {
      if (!optional_radius) return *p;
      v[i] = -1;  // absent: taken from the other radius below
      continue;
    }
    v[i] = std::get<Rational>(r);
  }
  const Rational &x = v[0], &y = v[1], &w = v[2], &h = v[3];
  if (w <= 0 || h <= 0) return std::string("a rectangle needs a positive width and height");
  // SVG 1.1, 9.2: a missing radius takes the other's; each is at most half the side.
  Rational rx = v[4] >= 0 ? v[4] : (v[5] >= 0 ? v[5] : Rational(0));
  Rational ry = v[5] >= 0 ? v[5] : rx;
  rx = std::min(rx, Rational(w / 2));
  ry = std::min(ry, Rational(h / 2));
  if (rx == 0 || ry == 0)
    return parsed_path("M " + t(x) + " " + t(y) + " H " + t(x + w) + " V " + t(y + h) + " H " +
                       t(x) + " Z");
  const std::string arc = " A " + t(rx) + " " + t(ry) + " 0 0 1 ";
  return parsed_path("M " + t(x + rx) + " " + t(y) + " H " + t(x + w - rx) + arc + t(x + w) + " " +
                     t(y + ry) + " V " + t(y + h - ry) + arc + t(x + w - rx) + " " + t(y + h) +
                     " H " + t(x + rx) + arc + t(x) + " " + t(y + h - ry) + " V " + t(y + ry) +
                     arc + t(x + rx) + " " + t(y) + " Z");
}

std::variant<CurvedRegion, std::string> ellipse_region(const pugi::xml_node& n, bool circle) {
  Rational v[4];
  const char* names[] = {"cx", "cy", circle ? "r" : "rx", "ry"};
  for (int i = 0; i < (circle ? 3 : 4); ++i) {
    auto r = number_attribute(n, names[i], i < 2 ? std::optional<Rational>(0) : std::nullopt);
    if (auto* p = std::get_if<std::string>(&r)) return *p;
    v[i] = std::get<Rational>(r);
  }
  if (circle) v[3] = v[2];
  if (v[2] <= 0 || v[3] <= 0) return std::string("an ellipse needs positive radii");
  const std::string arc = " A " + t(v[2]) + " " + t(v[3]) + " 0 0 1 ";
  return parsed_path("M " + t(v[0] + v[2]) + " " + t(v[1]) + arc + t(v[0] - v[2]) + " " + t(v[1]) +
                     arc + t(v[0] + v[2]) + " " + t(v[1]) + " Z");
}

}  // namespace

std::string style_property(const pugi::xml_node& node, const std::string& name, bool inherited) {
  for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) {
    const std::string style = n.attribute("style").value();
    std::size_t pos = 0;
    std::string found;
    while (pos < style.size()) {
      std::size_t end = style.find(';', pos);
      if (end == std::string::npos) end = style.size();
      const std::string decl = style.substr(pos, end - pos);
      const std::size_t colon = decl.find(':');
      if (colon != std::string::npos && trimmed(decl.substr(0, colon)) == name)
        found = trimmed(decl.substr(colon + 1));
      pos = end + 1;
    }
    if (!found.empty()) return found;
    if (auto a = n.attribute(name.c_str())) return trimmed(a.value());
    if (!inherited) break;
  }
  return "";
}

std::variant<Rational, std::string> number_attribute(const pugi::xml_node& node, const char* name,
                                                     std::optional<Rational> fallback) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    if (fallback) return *fallback;
    return "missing attribute " + std::string(name);
  }
  return length(a.value(), name);
}

std::variant<CurvedRegion, std::string> shape_region(const pugi::xml_node& n) {
  const std::string kind = n.name();
  if (kind == "path") {
    if (!n.attribute("d")) return std::string("a path without path data (d)");
    return parsed_path(n.attribute("d").value());
  }
  if (kind == "rect") return rect_region(n);
  if (kind == "ellipse") return ellipse_region(n, false);
  if (kind == "circle") return ellipse_region(n, true);
  // polygon and polyline: points "x,y x,y ..." (a polyline's fill closes it, as a polygon).
  std::string points = n.attribute("points").value();
  for (char& ch : points)
    if (ch == ',') ch = ' ';
  std::string data = "M " + trimmed(points);
  if (data.size() <= 2) return std::string("a polygon without points");
  // After M, further pairs are lines (SVG path data rules).
  return parsed_path(data + " Z");
}

}  // namespace cagecheck::detail
