#include "render/svg_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cagecheck::detail {

void DrawBox::add(const DrawPoint& p) {
  xmin = std::min(xmin, p.x);
  ymin = std::min(ymin, p.y);
  xmax = std::max(xmax, p.x);
  ymax = std::max(ymax, p.y);
}

void DrawBox::add_disc(const DrawPoint& c, double r) {
  add({c.x - r, c.y - r});
  add({c.x + r, c.y + r});
}

DrawBox DrawBox::squared(double fraction) const {
  if (empty()) return DrawBox{-1, -1, 1, 1};
  const double side = std::max({width(), height(), 1e-9}) * (1 + 2 * fraction);
  const double cx = 0.5 * (xmin + xmax);
  const double cy = 0.5 * (ymin + ymax);
  return DrawBox{cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2};
}

std::string svg_number(double v) {
  if (!std::isfinite(v)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s(buffer);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string short_number(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

// Appends a path command and its point. (Appending piece by piece also avoids GCC 12's false
// -Wrestrict alarm on `"M" + std::string`.)
void put(std::string& d, char command, const DrawPoint& p) {
  d += command;
  d += svg_number(p.x);
  d += ' ';
  d += svg_number(p.y);
}

}  // namespace

SvgPanel::SvgPanel(const DrawBox& box, double left, double top, double side)
    : box_(box),
      left_(left),
      top_(top),
      side_(side),
      scale_(side / std::max(box.width(), 1e-300)) {}

DrawPoint SvgPanel::pixel(const DrawPoint& p) const {
  return DrawPoint{left_ + (p.x - box_.xmin) * scale_, top_ + (box_.ymax - p.y) * scale_};
}

std::string SvgPanel::path_data(const std::vector<DrawCycle>& cycles) const {
  std::string d;
  for (const DrawCycle& cycle : cycles) {
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      put(d, i == 0 ? 'M' : 'L', pixel(cycle[i]));
    }
    if (!cycle.empty()) d += "Z";
  }
  return d;
}

std::string SvgPanel::outside_path_data(const std::vector<DrawCycle>& holes) const {
  std::string d;
  put(d, 'M', {left_, top_});
  put(d, 'L', {left_ + side_, top_});
  put(d, 'L', {left_ + side_, top_ + side_});
  put(d, 'L', {left_, top_ + side_});
  d += 'Z';
  return d + path_data(holes);
}

std::string SvgPanel::segments_data(const std::vector<DrawSegment>& segments) const {
  std::string d;
  for (const DrawSegment& s : segments) {
    put(d, 'M', pixel(s.first));
    put(d, 'L', pixel(s.second));
  }
  return d;
}

std::string SvgPanel::circle(const DrawPoint& centre, double radius,
                             const std::string& attributes) const {
  const DrawPoint c = pixel(centre);
  return "<circle cx=\"" + svg_number(c.x) + "\" cy=\"" + svg_number(c.y) + "\" r=\"" +
         svg_number(pixels(radius)) + "\" " + attributes + "/>\n";
}

std::string SvgPanel::cross(const DrawPoint& at, double size, const std::string& attributes) const {
  const DrawPoint c = pixel(at);
  std::string d;
  put(d, 'M', {c.x - size, c.y});
  put(d, 'L', {c.x + size, c.y});
  put(d, 'M', {c.x, c.y - size});
  put(d, 'L', {c.x, c.y + size});
  return "<path d=\"" + d + "\" " + attributes + "/>\n";
}

std::string SvgPanel::clip_definition(const std::string& id) const {
  return "<clipPath id=\"" + id + "\"><rect x=\"" + svg_number(left_) + "\" y=\"" +
         svg_number(top_) + "\" width=\"" + svg_number(side_) + "\" height=\"" + svg_number(side_) +
         "\"/></clipPath>\n";
}

std::string SvgPanel::frame() const {
  return "<rect x=\"" + svg_number(left_) + "\" y=\"" + svg_number(top_) + "\" width=\"" +
         svg_number(side_) + "\" height=\"" + svg_number(side_) +
         "\" fill=\"none\" stroke=\"#888\" stroke-width=\"1\"/>\n";
}

std::string SvgPanel::scale_bar() const {
  const double target = box_.width() / 5;
  const double power = std::pow(10.0, std::floor(std::log10(target)));
  double length = power;
  for (double m : {2.0, 5.0, 10.0}) {
    if (m * power <= target) length = m * power;
  }
  const double x0 = left_ + 12;
  const double y0 = top_ + side_ - 14;
  const double x1 = x0 + pixels(length);
  char label[64];
  std::snprintf(label, sizeof label, "%g", length);
  return "<g class=\"scale-bar\"><path d=\"M" + svg_number(x0) + " " + svg_number(y0 - 4) + "V" +
         svg_number(y0) + "H" + svg_number(x1) + "V" + svg_number(y0 - 4) +
         "\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\"/>" + "<text x=\"" +
         svg_number(0.5 * (x0 + x1)) + "\" y=\"" + svg_number(y0 - 7) +
         "\" font-size=\"11\" text-anchor=\"middle\" fill=\"#222\">" + label + "</text></g>\n";
}

}  // namespace cagecheck::detail
