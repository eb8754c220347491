// SVG path data read exactly (docs/scene-format.md, "Curved outlines").
#include <cagecheck/io/svg_path.hpp>

#include <catch2/catch.hpp>

using namespace cagecheck;

namespace {

CurvedRegion read(const char* text) {
  auto r = parse_svg_path(text);
  if (auto* p = std::get_if<SvgPathProblem>(&r)) FAIL("unexpected problem: " << p->message);
  return std::get<CurvedRegion>(r);
}

SvgPathProblem refused(const char* text) {
  auto r = parse_svg_path(text);
  REQUIRE(std::holds_alternative<SvgPathProblem>(r));
  return std::get<SvgPathProblem>(r);
}

}  // namespace

TEST_CASE("absolute and relative lines, closed, with exact decimals", "[svg]") {
  const CurvedRegion a = read("M 0 0 L 0.1 0 L 0.1 0.2 Z");
  const CurvedRegion b = read("m0,0 l.1,0 0,.2z");  // implicit lineto, no spaces
  const CurvedRegion c = read("M0 0H0.1V0.2z");
  REQUIRE(a.curves.size() == 1);
  REQUIRE(a.curves[0].segments.size() == 3);  // closed by the last segment back to the start
  CHECK(a.curves[0].segments[1].control ==
        std::vector<Point2>{{Rational(1, 10), 0}, {Rational(1, 10), Rational(1, 5)}});
  CHECK(a == b);
  CHECK(a == c);
  // An open subpath is closed as SVG's fill closes it.
  CHECK(read("M 0 0 L 0.1 0 L 0.1 0.2") == a);
  // Exponents and signs run together as SVG allows.
  CHECK(read("M0 0L1e-1 0L1E-1 2e-1-0.1 2e-1z").curves[0].segments[2].control[1] ==
        Point2{Rational(-1, 10), Rational(1, 5)});
}

TEST_CASE("curves: cubic, smooth cubic, quadratic, smooth quadratic", "[svg]") {
  const CurvedRegion c = read("M 0 0 C 1 0 2 1 2 2 S 3 4 4 4 Z");
  REQUIRE(c.curves[0].segments.size() == 3);
  // S reflects the last control point (2, 1) about the current point (2, 2).
  CHECK(c.curves[0].segments[1].control == std::vector<Point2>{{2, 2}, {2, 3}, {3, 4}, {4, 4}});
  const CurvedRegion q = read("M 0 0 q 1 1 2 0 t 2 0 Z");
  REQUIRE(q.curves[0].segments.size() == 3);
  CHECK(q.curves[0].segments[0].control == std::vector<Point2>{{0, 0}, {1, 1}, {2, 0}});
  // T reflects (1, 1) about (2, 0): (3, -1).
  CHECK(q.curves[0].segments[1].control == std::vector<Point2>{{2, 0}, {3, -1}, {4, 0}});
  // S after a line has no control point to reflect: the current point.
  CHECK(read("M 0 0 L 1 0 S 2 1 2 2 Z").curves[0].segments[1].control ==
        std::vector<Point2>{{1, 0}, {1, 0}, {2, 1}, {2, 2}});
}

TEST_CASE("subpaths: an outline and its holes, relative moves from the closed start", "[svg]") {
  const CurvedRegion r = read("M 0 0 L 4 0 L 4 4 L 0 4 Z m 1 1 l 1 0 l 0 1 z");
  REQUIRE(r.curves.size() == 2);
  // After Z the current point is the subpath's start (0, 0): m 1 1 moves to (1, 1).
  CHECK(r.curves[1].segments[0].control == std::vector<Point2>{{1, 1}, {2, 1}});
}

TEST_CASE("path data that cannot be read says where and why", "[svg]") {
  CHECK(refused("").message.find("empty") != std::string::npos);
  CHECK(refused("L 1 1").message.find("moveto") != std::string::npos);
  const SvgPathProblem missing = refused("M 0 0 L 1");
  CHECK(missing.message.find("ends where a number was expected") != std::string::npos);
  const SvgPathProblem letter = refused("M 0 0 X 1 1");
  CHECK(letter.offset == 6);
  CHECK(letter.message.find("'X'") != std::string::npos);
  const SvgPathProblem arc = refused("M 0 0 A 1 1 0 0 x 2 0 Z");
  CHECK(arc.offset == 16);
  CHECK(arc.message.find("arc flag (0 or 1), found 'x'") != std::string::npos);
  CHECK(refused("M 0 0 L 1 0 Z 3").message.find("command letter") != std::string::npos);
  CHECK(refused("M 0 0").message.find("encloses nothing") != std::string::npos);
}
