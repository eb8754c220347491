// An SVG drawing read as a scene (docs/cli.md, "import"). The walk keeps each element's
// transform (exact), skips what SVG does not draw, and refuses with the element's place what a
// scene cannot hold exactly: text, images, clones, shapes without fill, style sheets.
#include <cagecheck/io/svg_drawing.hpp>

#include "geometry/ring_geometry.hpp"
#include "io/svg_shapes.hpp"
#include "io/svg_transform.hpp"

#include <cagecheck/geometry/curved_region.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <cstring>

namespace cagecheck {
namespace {

using detail::Affine;
using detail::style_property;

struct Place {
  std::size_t line = 0, column = 0;
};

// Line and column (1-based) of a byte offset in the text.
Place place_of(std::string_view text, std::ptrdiff_t offset) {
  Place p{1, 1};
  for (std::ptrdiff_t i = 0; i < offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i) {
    if (text[static_cast<std::size_t>(i)] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

std::string element_name(const pugi::xml_node& n) {
  std::string out = n.name();
  if (const char* id = n.attribute("id").value(); *id) out += std::string("#") + id;
  return out;
}

// Elements SVG does not draw where they stand, and descriptions: skipped with what they hold.
bool not_drawn(const std::string& kind) {
  static const char* const names[] = {"title",    "desc",           "metadata",       "defs",
                                      "clipPath", "mask",           "symbol",         "marker",
                                      "pattern",  "linearGradient", "radialGradient", "filter"};
  return std::any_of(std::begin(names), std::end(names),
                     [&](const char* n) { return kind == n; }) ||
         kind.find(':') != std::string::npos;  // inkscape:*, sodipodi:* and other editors' data
}

// What a scene cannot hold, and what to do instead.
std::string refusal(const std::string& kind) {
  if (kind == "text" || kind == "tspan" || kind == "textPath")
    return "text is not read: convert it to a path (Inkscape: Path > Object to Path)";
  if (kind == "image")
    return "embedded images are not read: import a mask image with `cagecheck import mask.png "
           "--pixel-size S`";
  if (kind == "use")
    return "clones (<use>) are not read: unlink them (Inkscape: Edit > Clone > Unlink Clone)";
  if (kind == "line") return "a line has no area: draw the shape as a filled path";
  if (kind == "style")
    return "style sheets are not read: save the drawing with style attributes (Inkscape: "
           "Preferences > Input/Output > SVG output > Style attributes)";
  if (kind == "svg") return "nested <svg> viewports are not read: ungroup them";
  return "<" + kind + "> is not a shape cagecheck reads";
}

class DrawingReader {
 public:
  DrawingReader(std::string_view text, const SvgImportOptions& options)
      : text_(text), options_(options) {}

  std::variant<ImportedScene, SvgDrawingProblem> read() {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text_.data(), text_.size());
    if (!parsed) {
      const Place p = place_of(text_, parsed.offset);
      return SvgDrawingProblem{p.line, p.column, "",
                               std::string("not XML: ") + parsed.description()};
    }
    const pugi::xml_node root = doc.document_element();
    if (std::strcmp(root.name(), "svg") != 0)
      return problem(root, "the document's root is <" + std::string(root.name()) + ">, not <svg>");
    auto base = root_map(root);
    if (auto* p = std::get_if<SvgDrawingProblem>(&base)) return *p;
    scene_.name = root.child("title").child_value();
    if (auto p = walk(root, std::get<Affine>(base))) return *p;
    return finish(root);
  }

 private:
  std::string_view text_;
  const SvgImportOptions& options_;
  ImportedScene scene_;
  std::vector<std::pair<CurvedRegion, std::string>> shapes_;  // filled shapes, in document order
  std::optional<std::size_t> object_;                         // the shape with id "object"

  // The element's place: its '<' (pugixml's offset is its name's).
  Place place(const pugi::xml_node& n) const {
    std::ptrdiff_t at = n.offset_debug();
    if (at > 0 && text_[static_cast<std::size_t>(at - 1)] == '<') --at;
    return place_of(text_, at);
  }

  SvgDrawingProblem problem(const pugi::xml_node& n, std::string message) const {
    const Place p = place(n);
    return SvgDrawingProblem{p.line, p.column, element_name(n), std::move(message)};
  }

  // Scene units per user unit, and the mirror that puts y up.
  std::variant<Affine, SvgDrawingProblem> root_map(const pugi::xml_node& root) const;

  std::optional<SvgDrawingProblem> walk(const pugi::xml_node& parent, const Affine& map) {
    for (pugi::xml_node n = parent.first_child(); n; n = n.next_sibling()) {
      if (n.type() != pugi::node_element) continue;
      const std::string kind = n.name();
      if (not_drawn(kind) || style_property(n, "display", false) == "none") continue;
      Affine here = map;
      if (auto t = n.attribute("transform")) {
        auto m = detail::parse_transform(t.value());
        if (auto* p = std::get_if<std::string>(&m)) return problem(n, "transform: " + *p);
        here = map.after(std::get<Affine>(m));
      }
      if (kind == "g" || kind == "a") {
        if (auto p = walk(n, here)) return p;
        continue;
      }
      const bool shape = kind == "path" || kind == "rect" || kind == "ellipse" ||
                         kind == "polygon" || kind == "polyline" || kind == "circle";
      if (!shape) return problem(n, refusal(kind));
      const std::string visibility = style_property(n, "visibility", true);
      if (visibility == "hidden" || visibility == "collapse") continue;
      if (auto p = (kind == "circle" && std::strcmp(n.attribute("id").value(), "object") != 0)
                       ? add_circle(n, here)
                       : add_shape(n, here))
        return p;
    }
    return std::nullopt;
  }

  std::optional<SvgDrawingProblem> add_circle(const pugi::xml_node& n, const Affine& map);
  std::optional<SvgDrawingProblem> add_shape(const pugi::xml_node& n, const Affine& map);
  std::variant<ImportedScene, SvgDrawingProblem> finish(const pugi::xml_node& root);
};

// A physical length's unit in millimetres (SVG's absolute units; px is 1/96 in): 25.4 / 1,
// / 72, / 6 and / 96, in lowest terms (GMP's arithmetic is defined on canonical operands only).
std::optional<Rational> millimetres_per(const std::string& unit) {
  if (unit == "mm") return Rational(1);
  if (unit == "cm") return Rational(10);
  if (unit == "m") return Rational(1000);
  if (unit == "in") return Rational(127, 5);
  if (unit == "pt") return Rational(127, 360);
  if (unit == "pc") return Rational(127, 30);
  if (unit == "px" || unit.empty()) return Rational(127, 480);
  return std::nullopt;
}

std::variant<Affine, SvgDrawingProblem> DrawingReader::root_map(const pugi::xml_node& root) const {
  Rational k = options_.scale;
  if (!options_.units.empty()) {
    const auto target = millimetres_per(options_.units);
    if (!target || options_.units == "px" || options_.units == "pt" || options_.units == "pc")
      return problem(root, "unknown unit '" + options_.units + "' (m, cm, mm or in)");
    // One user unit is width / viewBox width of the width's unit (without a viewBox, a px).
    std::string width = root.attribute("width").value();
    std::size_t digits = width.find_first_not_of("0123456789.+-eE");
    const std::string unit = digits == std::string::npos ? "" : width.substr(digits);
    const ParsedNumber w = parse_exact_number(width.substr(0, digits));
    const auto per = millimetres_per(unit);
    if (!w.value || !per || *w.value <= 0)
      return problem(root,
                     "--units needs the root's width in a physical unit (e.g. "
                     "width=\"210mm\"), found width=\"" +
                         width + "\"");
    Rational user = *per;  // mm per user unit without a viewBox: the width's unit
    if (const char* vb = root.attribute("viewBox").value(); *vb) {
      std::string box = vb;
      for (char& ch : box)
        if (ch == ',') ch = ' ';
      std::vector<Rational> v;
      std::size_t pos = 0;
      while (pos < box.size()) {
        const std::size_t start = box.find_first_not_of(' ', pos);
        if (start == std::string::npos) break;
        const std::size_t end = std::min(box.find(' ', start), box.size());
        const ParsedNumber n = parse_exact_number(box.substr(start, end - start));
        if (!n.value) return problem(root, "viewBox=\"" + std::string(vb) + "\": " + n.problem);
        v.push_back(*n.value);
        pos = end;
      }
      if (v.size() != 4 || v[2] <= 0)
        return problem(root, "viewBox=\"" + std::string(vb) + "\" is not min-x min-y width height");
      user = *w.value * *per / v[2];
    }
    k *= user / *target;
  }
  return Affine{k, 0, 0, options_.y_down ? k : -k, 0, 0};
}

std::optional<SvgDrawingProblem> DrawingReader::add_circle(const pugi::xml_node& n,
                                                           const Affine& map) {
  Rational v[3];
  const char* names[] = {"cx", "cy", "r"};
  for (int i = 0; i < 3; ++i) {
    auto r =
        detail::number_attribute(n, names[i], i < 2 ? std::optional<Rational>(0) : std::nullopt);
    if (auto* p = std::get_if<std::string>(&r)) return problem(n, *p);
    v[i] = std::get<Rational>(r);
  }
  const Point2 centre = map.apply(Point2{v[0], v[1]});
  if (std::strcmp(n.attribute("id").value(), "reference") == 0) {
    scene_.reference = centre;
    return std::nullopt;
  }
  // A circle stays one where the map is a similarity with a rational factor.
  const bool similar = (map.a == map.d && map.b == -map.c) || (map.a == -map.d && map.b == map.c);
  const Rational s2 = map.a * map.a + map.b * map.b;
  mpz_class num, den;
  mpz_sqrt(num.get_mpz_t(), s2.get_num_mpz_t());
  mpz_sqrt(den.get_mpz_t(), s2.get_den_mpz_t());
  if (!similar || Rational(num, den) * Rational(num, den) != s2)
    return problem(n, "its transform does not keep the robot round with an exact radius");
  if (v[2] <= 0) return problem(n, "a robot's radius must be positive");
  scene_.robots.push_back(Robot{centre, v[2] * Rational(num, den)});
  return std::nullopt;
}

std::optional<SvgDrawingProblem> DrawingReader::add_shape(const pugi::xml_node& n,
                                                          const Affine& map) {
  const std::string fill = style_property(n, "fill", true);
  if (fill == "none")
    return problem(n,
                   "the shape has no fill (fill: none): cagecheck reads filled shapes; give "
                   "it a fill or remove it");
  auto region = detail::shape_region(n);
  if (auto* p = std::get_if<std::string>(&region)) return problem(n, *p);
  auto moved = detail::transformed(std::get<CurvedRegion>(region), map);
  if (auto* p = std::get_if<std::string>(&moved)) return problem(n, *p);
  CurvedRegion shape = std::get<CurvedRegion>(moved);
  const std::string rule = style_property(n, "fill-rule", true);
  if (rule != "evenodd" && shape.curves.size() > 1) {
    // The nonzero rule (SVG's default) fills a hole drawn the same way round as its outline.
    const std::optional<bool> same = nonzero_fill_is_even_odd(shape);
    if (!same)
      return problem(n,
                     "cannot tell whether the nonzero fill rule fills the same points as "
                     "even-odd here (subpaths within a hair of each other)");
    if (!*same)
      return problem(n,
                     "by the nonzero fill rule this shape fills a subpath drawn the same way "
                     "round as the one around it, where cagecheck's even-odd rule leaves a "
                     "hole: reverse that subpath, or set fill-rule: evenodd if it is a hole");
  }
  if (std::strcmp(n.attribute("id").value(), "object") == 0) {
    if (object_) return problem(n, "a second element with id 'object'");
    object_ = shapes_.size();
  }
  const Place p = place(n);
  shapes_.emplace_back(std::move(shape),
                       element_name(n) + " (line " + std::to_string(p.line) + ")");
  return std::nullopt;
}

// The area of a region's enclosing box: which shape is the largest, when none is named.
Rational box_area(const CurvedRegion& r) {
  const geom::BoundingBox b = geom::bounding_box(enclosing_points(r));
  return b.width() * b.height();
}

std::variant<ImportedScene, SvgDrawingProblem> DrawingReader::finish(const pugi::xml_node& root) {
  if (shapes_.empty()) return problem(root, "the drawing has no filled shape for the object");
  std::size_t chosen = 0;
  if (object_) {
    chosen = *object_;
    scene_.notes.push_back("the object is the element with id 'object'");
  } else {
    Rational largest = box_area(shapes_[0].first);
    for (std::size_t i = 1; i < shapes_.size(); ++i) {
      const Rational area = box_area(shapes_[i].first);
      if (area > largest) largest = area, chosen = i;
    }
    scene_.notes.push_back("no element has id 'object': the object is the largest shape");
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (i == chosen) {
      scene_.object = shapes_[i].first;
      scene_.object_element = shapes_[i].second;
    } else {
      scene_.obstacles.push_back(shapes_[i].first);
      scene_.obstacle_elements.push_back(shapes_[i].second);
    }
  }
  return scene_;
}

}  // namespace

std::variant<ImportedScene, SvgDrawingProblem> read_svg_drawing(std::string_view text,
                                                                const SvgImportOptions& options) {
  return DrawingReader(text, options).read();
}

}  // namespace cagecheck
