// Exact SVG transforms (docs/cli.md, "import"). Rotations other than quarter turns and skews
// have irrational entries or shear arcs out of their endpoint form, so they are refused with
// what to do instead.
#include "io/svg_transform.hpp"

#include <cctype>
#include <vector>

namespace cagecheck::detail {
namespace {

// A transform function's name and numbers, read from `text` at `pos`.
struct TransformCall {
  std::string name;
  std::vector<Rational> args;
};

bool separator(char ch) {
  return std::isspace(static_cast<unsigned char>(ch)) || ch == ',';
}

std::variant<TransformCall, std::string> next_call(std::string_view text, std::size_t& pos) {
  while (pos < text.size() && separator(text[pos])) ++pos;
  TransformCall call;
  while (pos < text.size() && std::isalpha(static_cast<unsigned char>(text[pos])))
    call.name.push_back(text[pos++]);
  while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  if (call.name.empty() || pos >= text.size() || text[pos] != '(')
    return "expected a transform such as translate(x y), found '" +
           std::string(text.substr(pos < text.size() ? pos : text.size(), 12)) + "'";
  const std::size_t close = text.find(')', pos);
  if (close == std::string_view::npos) return "a transform's '(' has no ')'";
  std::string_view inside = text.substr(pos + 1, close - pos - 1);
  pos = close + 1;
  std::size_t i = 0;
  while (i < inside.size()) {
    while (i < inside.size() && separator(inside[i])) ++i;
    if (i >= inside.size()) break;
    std::size_t j = i;
    while (j < inside.size() && !separator(inside[j])) ++j;
    const ParsedNumber n = parse_exact_number(inside.substr(i, j - i));
    if (!n.value) return call.name + "(" + std::string(inside) + "): " + n.problem;
    call.args.push_back(*n.value);
    i = j;
  }
  return call;
}

// A rotation by a multiple of 90 degrees about (cx, cy): the only exact ones.
std::variant<Affine, std::string> quarter_turn(const Rational& degrees, const Rational& cx,
                                               const Rational& cy) {
  const Rational turns = degrees / 90;
  if (turns.get_den() != 1)
    return "rotate(" + to_exact_text(degrees) +
           ") is irrational: only quarter turns are exact (apply the rotation to the path "
           "itself, e.g. Inkscape's Path > Object to Path, and save without transforms)";
  long k = mpz_class(turns.get_num() % 4).get_si();
  if (k < 0) k += 4;
  const int cs[] = {1, 0, -1, 0}, sn[] = {0, 1, 0, -1};
  const Affine r{cs[k], sn[k], -sn[k], cs[k], 0, 0};
  const Affine to{1, 0, 0, 1, cx, cy}, back{1, 0, 0, 1, -cx, -cy};
  return to.after(r.after(back));
}

std::variant<Affine, std::string> call_map(const TransformCall& t) {
  const auto& v = t.args;
  const auto count = [&](std::size_t lo, std::size_t hi) {
    return v.size() >= lo && v.size() <= hi;
  };
  if (t.name == "matrix" && count(6, 6)) return Affine{v[0], v[1], v[2], v[3], v[4], v[5]};
  if (t.name == "translate" && count(1, 2))
    return Affine{1, 0, 0, 1, v[0], v.size() > 1 ? v[1] : Rational(0)};
  if (t.name == "scale" && count(1, 2)) return Affine{v[0], 0, 0, v.size() > 1 ? v[1] : v[0], 0, 0};
  if (t.name == "rotate" && (count(1, 1) || count(3, 3)))
    return quarter_turn(v[0], v.size() > 1 ? v[1] : Rational(0), v.size() > 1 ? v[2] : Rational(0));
  if (t.name == "skewX" || t.name == "skewY")
    return t.name + " is not supported: apply it to the path itself and save without transforms";
  return "cannot read " + t.name + " with " + std::to_string(v.size()) + " numbers";
}

// An arc under the linear part (a c; b d) of a map: new radii, rotation and sweep, where the map
// keeps the endpoint form exact.
std::optional<EllipticalArc> mapped_arc(EllipticalArc arc, const Affine& m) {
  const Rational turns = arc.rotation_degrees / 90;
  const bool axis_aligned = turns.get_den() == 1;
  const bool quarter = mpz_class(turns.get_num() % 2) != 0 && axis_aligned;  // axes swapped
  if (m.b == 0 && m.c == 0) {                                                // diag(a, d)
    const Rational sa = abs(m.a), sd = abs(m.d);
    if (sa == sd) {
      arc.rx *= sa, arc.ry *= sa;
    } else if (axis_aligned) {
      arc.rx *= quarter ? sd : sa;
      arc.ry *= quarter ? sa : sd;
    } else {
      return std::nullopt;
    }
    if ((m.a < 0) != (m.d < 0)) {  // a mirror: the angle and the turning direction flip
      arc.rotation_degrees = -arc.rotation_degrees;
      arc.sweep = !arc.sweep;
    }
    return arc;
  }
  if (m.a == 0 && m.d == 0) {  // (0 c; b 0) = diag(c, b) after the swap of x and y
    arc.rotation_degrees = 90 - arc.rotation_degrees;
    arc.sweep = !arc.sweep;
    return mapped_arc(arc, Affine{m.c, 0, 0, m.b, 0, 0});
  }
  return std::nullopt;
}

}  // namespace

Affine Affine::after(const Affine& i) const {
  return Affine{a * i.a + c * i.b, b * i.a + d * i.b,     a * i.c + c * i.d,
                b * i.c + d * i.d, a * i.e + c * i.f + e, b * i.e + d * i.f + f};
}

std::variant<Affine, std::string> parse_transform(std::string_view text) {
  Affine total;
  std::size_t pos = 0;
  while (true) {
    while (pos < text.size() && separator(text[pos])) ++pos;
    if (pos >= text.size()) return total;
    auto call = next_call(text, pos);
    if (auto* p = std::get_if<std::string>(&call)) return *p;
    auto map = call_map(std::get<TransformCall>(call));
    if (auto* p = std::get_if<std::string>(&map)) return *p;
    total = total.after(std::get<Affine>(map));  // the list applies right to left
  }
}

std::variant<CurvedRegion, std::string> transformed(const CurvedRegion& region, const Affine& m) {
  if (m.a * m.d - m.b * m.c == 0) return std::string("the transform flattens the shape to a line");
  CurvedRegion out = region;
  for (ClosedCurve& curve : out.curves) {
    for (CurveSegment& s : curve.segments) {
      for (Point2& p : s.control) p = m.apply(p);
      if (!s.arc) continue;
      const auto arc = mapped_arc(*s.arc, m);
      if (!arc)
        return std::string(
            "this transform shears an elliptical arc (only quarter turns, mirrors and scaling "
            "keep arcs exact): apply it to the path itself and save without transforms");
      s.arc = *arc;
    }
  }
  return out;
}

}  // namespace cagecheck::detail
