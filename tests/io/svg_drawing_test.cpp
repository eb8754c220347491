// SVG drawings read as scenes (docs/cli.md, "import"): which element becomes what, exact
// transforms and units, the y axis, the file written and read back, and the refusals with the
// element's line and column.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/svg_drawing.hpp>
#include <cagecheck/io/svg_path.hpp>

#include <catch2/catch.hpp>

using namespace cagecheck;

namespace {

ImportedScene drawing(const std::string& body, const SvgImportOptions& options = {},
                      const std::string& root = "") {
  const std::string text =
      "<svg xmlns=\"http://www.w3.org/2000/svg\"" + root + ">\n" + body + "\n</svg>\n";
  auto r = read_svg_drawing(text, options);
  if (auto* p = std::get_if<SvgDrawingProblem>(&r))
    FAIL(p->line << ":" << p->column << " " << p->element << ": " << p->message);
  return std::get<ImportedScene>(r);
}

SvgDrawingProblem refused(const std::string& body) {
  const std::string text = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n" + body + "\n</svg>\n";
  auto r = read_svg_drawing(text, {});
  REQUIRE(std::holds_alternative<SvgDrawingProblem>(r));
  return std::get<SvgDrawingProblem>(r);
}

CurvedRegion path(const char* d) {
  return std::get<CurvedRegion>(parse_svg_path(d));
}

}  // namespace

TEST_CASE("a drawing's elements become the object, robots, obstacles and reference", "[import]") {
  const ImportedScene s = drawing(
      "<title>two parts</title>\n"
      "<rect x=\"0\" y=\"0\" width=\"1\" height=\"1\"/>\n"
      "<path id=\"object\" d=\"M 0 0 L 4 0 L 4 2 Z\"/>\n"
      "<circle cx=\"1\" cy=\"3\" r=\"0.5\"/>\n"
      "<circle id=\"reference\" cx=\"2\" cy=\"1\" r=\"0.1\" fill=\"none\"/>");
  CHECK(s.name == "two parts");
  // y mirrored: the drawing reads upright.
  CHECK(s.object == path("M 0 0 L 4 0 L 4 -2 Z"));
  REQUIRE(s.obstacles.size() == 1);
  CHECK(s.obstacles[0] == path("M 0 0 H 1 V -1 H 0 Z"));
  CHECK(s.object_element == "path#object (line 4)");
  REQUIRE(s.robots.size() == 1);
  CHECK(s.robots[0].center == Point2{1, -3});
  CHECK(s.robots[0].radius == Rational(1, 2));
  CHECK(s.reference == Point2{2, -1});
}

TEST_CASE("without an element named object the largest shape is the object", "[import]") {
  const ImportedScene s =
      drawing("<rect width=\"1\" height=\"1\"/><ellipse cx=\"5\" cy=\"5\" rx=\"3\" ry=\"2\"/>",
              SvgImportOptions{1, "", true});
  CHECK(s.object == path("M 8 5 A 3 2 0 0 1 2 5 A 3 2 0 0 1 8 5 Z"));
  CHECK(s.obstacles.size() == 1);
}

TEST_CASE("transforms and units are exact", "[import]") {
  // translate(10) rotate(90) scale(2): (x, y) -> (10 - 2y, 2x); then mm to m and y up.
  const ImportedScene s = drawing(
      "<g transform=\"translate(10 0)\"><path id=\"object\" transform=\"rotate(90) scale(2)\" "
      "d=\"M 0 0 H 3 A 1 1 0 0 1 3 2 Z\"/></g>",
      SvgImportOptions{1, "m", false}, " width=\"200mm\" height=\"100mm\" viewBox=\"0 0 100 50\"");
  // One user unit is 2 mm = 1/500 m. The arc's radius scales by 2 and its sweep stays (a turn
  // keeps the direction; the mirror for y up flips it).
  CHECK(s.object == path("M 0.02 0 V -0.012 A 0.004 0.004 90 0 0 0.012 -0.012 Z"));
}

TEST_CASE("what a scene cannot hold is refused with the element's place", "[import]") {
  SvgDrawingProblem p = refused("<path d=\"M 0 0 H 1 V 1 Z\"/>\n  <text x=\"0\">hi</text>");
  CHECK(p.line == 3);
  CHECK(p.column == 3);
  CHECK(p.element == "text");
  CHECK(p.message.find("Object to Path") != std::string::npos);
  CHECK(refused("<path id=\"a\" fill=\"none\" d=\"M 0 0 H 1 V 1 Z\"/>").message.find("no fill") !=
        std::string::npos);
  CHECK(
      refused("<g style=\"fill:none\"><path d=\"M 0 0 H 1 V 1 Z\"/></g>").message.find("no fill") !=
      std::string::npos);
  CHECK(refused("<path transform=\"rotate(30)\" d=\"M 0 0 H 1 V 1 Z\"/>")
            .message.find("only quarter turns") != std::string::npos);
  CHECK(refused("<path transform=\"scale(1 2)\" d=\"M 0 0 A 1 2 30 0 1 1 1 Z\"/>")
            .message.find("shears an elliptical arc") != std::string::npos);
  CHECK(refused("<style>.a{fill:red}</style>").message.find("style sheets") != std::string::npos);
  // Nonzero (the default) with the hole drawn the same way round as the outline.
  CHECK(refused("<path d=\"M 0 0 H 4 V 4 H 0 Z M 1 1 H 3 V 3 H 1 Z\"/>").message.find("nonzero") !=
        std::string::npos);
  CHECK(refused("<path d=\"M 0 0 H 4 Q 2\"/>").message.find("at character") != std::string::npos);
  auto bad = read_svg_drawing("<svg><path></svg>", {});
  REQUIRE(std::holds_alternative<SvgDrawingProblem>(bad));
  CHECK(std::get<SvgDrawingProblem>(bad).message.find("not XML") != std::string::npos);
}

TEST_CASE("a hole drawn the other way round is a hole under the nonzero rule", "[import]") {
  const ImportedScene s = drawing("<path d=\"M 0 0 H 4 V 4 H 0 Z M 1 1 V 3 H 3 V 1 Z\"/>");
  CHECK(s.object.curves.size() == 2);
  CHECK(nonzero_fill_is_even_odd(path("M 0 0 H 4 V 4 H 0 Z M 1 1 V 3 H 3 V 1 Z")) == true);
  CHECK(nonzero_fill_is_even_odd(path("M 0 0 H 4 V 4 H 0 Z M 5 0 H 6 V 1 H 5 Z")) == true);
  CHECK(nonzero_fill_is_even_odd(path("M 0 0 H 4 V 4 H 0 Z M 1 1 H 3 V 3 H 1 Z")) == false);
}

TEST_CASE("the written scene reads back to the same curves", "[import]") {
  ImportedScene s = drawing(
      "<path id=\"object\" d=\"M 0 0 C 1 1 2 1 3 0 Q 3 -2 1.5 -2 A 1.5 1 0 0 1 0 0 Z\"/>"
      "<circle cx=\"1.5\" cy=\"-0.5\" r=\"0.25\"/>"
      "<polygon points=\"5,5 6,5 6,6\"/>");
  s.flatten_tolerance = Rational(1, 300);
  const std::string text = imported_scene_text(s, "test.svg");
  const CurvedScene read = parse_curved_scene_text(text, "test");
  REQUIRE(read.object);
  CHECK(*read.object == s.object);
  REQUIRE(read.obstacles.size() == 1);
  CHECK(*read.obstacles[0] == s.obstacles[0]);
  CHECK(read.scene.robots.size() == 1);
  CHECK(read.flatten_tolerance == Rational(1, 300));
}

TEST_CASE("path data written for a region reads back to it, exactly", "[import][svg]") {
  const CurvedRegion r = path("M 0 0 L 1/3 0 C 1 1 2 1 2 0 A 1 2 15 1 0 3 -1 V -2 H 0 Z");
  CHECK(svg_path_text(r).find("1/3") != std::string::npos);
  CHECK(path(svg_path_text(r).c_str()) == r);
  CHECK(to_exact_text(Rational(1, 8)) == "0.125");
  CHECK(to_exact_text(Rational(-3, 40)) == "-0.075");
  CHECK(to_exact_text(Rational(7)) == "7");
  CHECK(to_exact_text(Rational(2, 3)) == "2/3");
}
