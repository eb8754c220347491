// SVG path data, read exactly (docs/scene-format.md, "Curved outlines"): the grammar of SVG 1.1's
// path data.
#include <cagecheck/io/svg_path.hpp>

#include <cctype>
#include <optional>

namespace cagecheck {
namespace {

bool is_command(char c) {
  return std::string_view("MmLlHhVvCcSsQqTtZzAa").find(c) != std::string_view::npos;
}

class PathReader {
 public:
  explicit PathReader(std::string_view text) : text_(text) {}

  std::variant<CurvedRegion, SvgPathProblem> read() {
    skip_separators();
    if (at_end()) return problem("the path is empty");
    char command = 0;
    while (true) {
      skip_separators();
      if (at_end()) break;
      if (is_command(text_[pos_])) {
        command = text_[pos_++];
      } else if (command == 0 || command == 'Z' || command == 'z') {
        return problem("expected a command letter (M, L, H, V, C, S, Q, T, A or Z), found '" +
                       std::string(1, text_[pos_]) + "'");
      } else if (command == 'M') {
        command = 'L';  // numbers after a moveto's first pair are lineto's
      } else if (command == 'm') {
        command = 'l';
      }
      if (first_ && command != 'M' && command != 'm')
        return problem("a path starts with a moveto (M or m)");
      if (auto p = step(command)) return *p;
    }
    close_subpath();
    if (region_.curves.empty()) return problem("the path encloses nothing");
    return region_;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  bool first_ = true;
  bool started_ = false;  // a subpath is open (after a moveto)
  CurvedRegion region_;
  ClosedCurve current_;
  Point2 start_, point_;
  std::optional<Point2> cubic_reflect_, quad_reflect_;  // control points for S and T

  bool at_end() const { return pos_ >= text_.size(); }

  SvgPathProblem problem(std::string message) const { return SvgPathProblem{pos_, message}; }

  void skip_separators() {
    while (!at_end() &&
           (std::isspace(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == ','))
      ++pos_;
  }

  // An SVG number: sign, digits with an optional point, an optional exponent.
  std::variant<Rational, SvgPathProblem> number() {
    skip_separators();
    const std::size_t begin = pos_;
    std::size_t i = pos_;
    if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i, ++digits;
    if (i < text_.size() && text_[i] == '.') {
      ++i;
      while (i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i, ++digits;
    }
    if (digits == 0) {
      return at_end() ? problem("the path ends where a number was expected")
                      : problem("expected a number, found '" + std::string(1, text_[pos_]) + "'");
    }
    if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
      if (j < text_.size() && std::isdigit(static_cast<unsigned char>(text_[j]))) {
        while (j < text_.size() && std::isdigit(static_cast<unsigned char>(text_[j]))) ++j;
        i = j;
      }
    }
    // cagecheck's extension: a fraction `p/q` (exact numbers that have no finite decimal form,
    // as `cagecheck import` writes them); SVG's own numbers never hold a '/'.
    if (i + 1 < text_.size() && text_[i] == '/' &&
        std::isdigit(static_cast<unsigned char>(text_[i + 1]))) {
      ++i;
      while (i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]))) ++i;
    }
    const ParsedNumber parsed = parse_exact_number(text_.substr(begin, i - begin));
    if (!parsed.value) return problem(parsed.problem);
    pos_ = i;
    return *parsed.value;
  }

  // An arc's flag: the digit 0 or 1, which needs no separator after it.
  std::variant<bool, SvgPathProblem> flag() {
    skip_separators();
    if (!at_end() && (text_[pos_] == '0' || text_[pos_] == '1')) return text_[pos_++] == '1';
    return at_end() ? problem("the path ends where an arc flag (0 or 1) was expected")
                    : problem("expected an arc flag (0 or 1), found '" +
                              std::string(1, text_[pos_]) + "'");
  }

  // An elliptical arc's arguments (rx ry rotation large-arc sweep x y) and the segment, by SVG
  // 1.1's rules (F.6.2): no segment where the ends agree, a line where a radius is 0, radii
  // taken as absolute values.
  std::optional<SvgPathProblem> arc(bool relative) {
    std::vector<Rational> v, end;
    if (auto p = numbers(3, v)) return p;
    auto large = flag();
    if (auto* p = std::get_if<SvgPathProblem>(&large)) return *p;
    auto sweep = flag();
    if (auto* p = std::get_if<SvgPathProblem>(&sweep)) return *p;
    if (auto p = numbers(2, end)) return p;
    const Point2 from = point_, to = at(end[0], end[1], relative);
    if (from == to) return std::nullopt;
    if (v[0] == 0 || v[1] == 0) {
      add({from, to});
      return std::nullopt;
    }
    current_.segments.push_back(CurveSegment{
        {from, to},
        EllipticalArc{abs(v[0]), abs(v[1]), v[2], std::get<bool>(large), std::get<bool>(sweep)}});
    point_ = to;
    return std::nullopt;
  }

  // `count` numbers into `out`, or the problem.
  std::optional<SvgPathProblem> numbers(std::size_t count, std::vector<Rational>& out) {
    out.clear();
    for (std::size_t k = 0; k < count; ++k) {
      auto n = number();
      if (auto* p = std::get_if<SvgPathProblem>(&n)) return *p;
      out.push_back(std::get<Rational>(n));
    }
    return std::nullopt;
  }

  Point2 at(const Rational& x, const Rational& y, bool relative) const {
    return relative ? Point2{point_.x + x, point_.y + y} : Point2{x, y};
  }

  void add(std::vector<Point2> control) {
    bool moves = false;
    for (const Point2& p : control) moves = moves || !(p == control.front());
    if (moves) current_.segments.push_back(CurveSegment{std::move(control)});
    point_ = current_.segments.empty() ? point_ : current_.segments.back().control.back();
  }

  void close_subpath() {
    if (!started_) return;
    if (!(point_ == start_)) current_.segments.push_back(CurveSegment{{point_, start_}});
    if (!current_.segments.empty()) region_.curves.push_back(std::move(current_));
    current_ = ClosedCurve{};
    point_ = start_;
    started_ = false;
  }

  // Starts a subpath at the current point when a drawing command follows a closepath.
  void ensure_started() {
    if (started_) return;
    start_ = point_;
    started_ = true;
  }

  std::optional<SvgPathProblem> step(char command) {
    const bool relative = std::islower(static_cast<unsigned char>(command));
    const char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
    std::vector<Rational> v;
    std::optional<Point2> cubic, quad;  // this command's last control point, for S and T
    if (kind == 'Z') {
      close_subpath();
      cubic_reflect_.reset();
      quad_reflect_.reset();
      return std::nullopt;
    }
    if (kind == 'A') {
      ensure_started();
      cubic_reflect_.reset();
      quad_reflect_.reset();
      return arc(relative);
    }
    const std::size_t count = kind == 'H' || kind == 'V'   ? 1
                              : kind == 'C'                ? 6
                              : kind == 'S' || kind == 'Q' ? 4
                                                           : 2;
    if (auto p = numbers(count, v)) return p;
    if (kind == 'M') {
      close_subpath();
      first_ = false;
      point_ = at(v[0], v[1], relative);
      start_ = point_;
      started_ = true;
    } else {
      ensure_started();
      const Point2 from = point_;
      if (kind == 'L' || kind == 'T') {
        const Point2 to = at(v[0], v[1], relative);
        if (kind == 'L') {
          add({from, to});
        } else {
          const Point2 c = quad_reflect_.value_or(from);
          add({from, c, to});
          quad = c;
        }
      } else if (kind == 'H') {
        add({from, Point2{relative ? from.x + v[0] : v[0], from.y}});
      } else if (kind == 'V') {
        add({from, Point2{from.x, relative ? from.y + v[0] : v[0]}});
      } else if (kind == 'C') {
        const Point2 c2 = at(v[2], v[3], relative);
        add({from, at(v[0], v[1], relative), c2, at(v[4], v[5], relative)});
        cubic = c2;
      } else if (kind == 'S') {
        const Point2 c1 = cubic_reflect_.value_or(from);
        const Point2 c2 = at(v[0], v[1], relative);
        add({from, c1, c2, at(v[2], v[3], relative)});
        cubic = c2;
      } else {  // Q
        const Point2 c = at(v[0], v[1], relative);
        add({from, c, at(v[2], v[3], relative)});
        quad = c;
      }
    }
    // The reflection of this command's last control point about the new current point.
    cubic_reflect_ =
        cubic ? std::optional<Point2>(Point2{2 * point_.x - cubic->x, 2 * point_.y - cubic->y})
              : std::nullopt;
    quad_reflect_ =
        quad ? std::optional<Point2>(Point2{2 * point_.x - quad->x, 2 * point_.y - quad->y})
             : std::nullopt;
    return std::nullopt;
  }
};

// Appends " x y" (exact).
void append_point(std::string& out, const Point2& p) {
  out.append(" ").append(to_exact_text(p.x)).append(" ").append(to_exact_text(p.y));
}

// Appends one segment's command from the current point (its first control point).
void append_segment(std::string& out, const CurveSegment& s) {
  const Point2& from = s.control.front();
  const Point2& to = s.control.back();
  if (s.arc) {
    out.append(" A ").append(to_exact_text(s.arc->rx)).append(" ");
    out.append(to_exact_text(s.arc->ry)).append(" ");
    out.append(to_exact_text(s.arc->rotation_degrees));
    out.append(s.arc->large_arc ? " 1" : " 0").append(s.arc->sweep ? " 1" : " 0");
    append_point(out, to);
    return;
  }
  if (s.control.size() == 2) {
    if (from.y == to.y) {
      out.append(" H ").append(to_exact_text(to.x));
    } else if (from.x == to.x) {
      out.append(" V ").append(to_exact_text(to.y));
    } else {
      out.append(" L");
      append_point(out, to);
    }
    return;
  }
  out.append(s.control.size() == 3 ? " Q" : " C");
  for (std::size_t i = 1; i < s.control.size(); ++i) append_point(out, s.control[i]);
}

}  // namespace

std::variant<CurvedRegion, SvgPathProblem> parse_svg_path(std::string_view text) {
  return PathReader(text).read();
}

std::string svg_path_text(const CurvedRegion& region) {
  std::string out;
  for (const ClosedCurve& c : region.curves) {
    if (c.segments.empty()) continue;
    out.append(out.empty() ? "M" : " M");
    append_point(out, c.segments.front().control.front());
    // The closing segment is implied by Z when it is a straight line back to the start.
    std::size_t n = c.segments.size();
    const CurveSegment& last = c.segments.back();
    if (n > 1 && last.control.size() == 2 && !last.arc) --n;
    for (std::size_t i = 0; i < n; ++i) append_segment(out, c.segments[i]);
    out.append(" Z");
  }
  return out;
}

}  // namespace cagecheck
