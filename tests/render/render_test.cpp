// Pictures (issue 6): the slice drawn is the slice computed, and the SVG and HTML say what they
// show. Areas are compared in doubles against the exact areas of the slice report: drawings are
// doubles, the report is exact.
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/render/html_report.hpp>
#include <cagecheck/render/render_svg.hpp>
#include <cagecheck/render/slice_drawing.hpp>

#include <catch2/catch.hpp>

#include "support/hand_checked_scenes.hpp"

#include <cmath>
#include <string>

using namespace cagecheck;
using cagecheck::test::kSquareInFour;

namespace {

Scene scene_from(const std::string& text) {
  return parse_scene(text, "test.yaml");
}

// kSquareInFour (hand_checked_scenes.hpp): free square [-0.7, 0.7]^2 at theta = 0, area 49/25,
// farthest corner at distance 0.7 sqrt 2.

const char* kSquareBetweenTwo = R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [2.2, 0], radius: 0.5}
  - {center: [-2.2, 0], radius: 0.5}
)";

double face_area(const DrawFace& face) {
  double twice = 0;
  for (const DrawCycle& c : face) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      const DrawPoint& a = c[i];
      const DrawPoint& b = c[(i + 1) % c.size()];
      twice += a.x * b.y - b.x * a.y;
    }
  }
  return twice / 2;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the drawn start component is the slice's: same area, same farthest point", "[render]") {
  const Scene scene = scene_from(kSquareInFour);
  const SliceDrawing d = draw_slice(scene, identity_rotation(), 32);
  CHECK_FALSE(d.start_unbounded);
  REQUIRE(d.start_faces.size() == 1);
  CHECK(face_area(d.start_faces[0]) == Approx(49.0 / 25));
  REQUIRE(d.farthest);
  CHECK(std::hypot(d.farthest->x, d.farthest->y) == Approx(0.7 * std::sqrt(2.0)));
  CHECK(d.report.bounded == Knowledge::Yes);
  CHECK_FALSE(d.covered_faces.empty());
  CHECK_FALSE(d.boundary.empty());
}

TEST_CASE("a drawn start component agrees with the exact area at a turned orientation",
          "[render]") {
  const Scene scene = scene_from(kSquareInFour);
  const ExactRotation r = rotation_near(0.3, 1e-9);
  const SliceDrawing d = draw_slice(scene, r, 48);
  REQUIRE(d.report.outer.component.area);
  double drawn = 0;
  for (const DrawFace& f : d.start_faces) drawn += face_area(f);
  // Same arrangement, so the same area up to double rounding of the vertices.
  CHECK(drawn == Approx(to_double(*d.report.outer.component.area)).epsilon(1e-9));
}

TEST_CASE("an escaping slice is drawn unbounded, without a farthest point", "[render]") {
  const SliceDrawing d = draw_slice(scene_from(kSquareBetweenTwo), identity_rotation(), 32);
  CHECK(d.start_unbounded);
  CHECK_FALSE(d.unbounded_holes.empty());
  CHECK_FALSE(d.farthest);
  CHECK(d.report.bounded == Knowledge::No);
}

TEST_CASE("a penetrating pose has no start component and says what it overlaps", "[render]") {
  const Scene scene = scene_from(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [1.2, 0], radius: 0.5}
)");
  const SliceDrawing d = draw_slice(scene, identity_rotation(), 16);
  CHECK(d.start_faces.empty());
  CHECK_FALSE(d.start_unbounded);
  const std::string svg = render_svg(scene, identity_rotation());
  CHECK(svg.find("overlaps robots[0]") != std::string::npos);
}

TEST_CASE("the SVG draws every robot, a scale bar per panel, a legend and the threshold",
          "[render]") {
  Scene scene = scene_from(kSquareInFour);
  scene.threshold = Rational(1);
  const std::string svg = render_svg(scene, identity_rotation());
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(count(svg, "class=\"robot\"") == 4);
  CHECK(count(svg, "class=\"scale-bar\"") == 2);
  CHECK(count(svg, "class=\"legend\"") == 1);
  CHECK(count(svg, "stroke-dasharray=\"6 4\"") == 1);  // the threshold circle
  CHECK(svg.find("start component: bounded; beyond d: stays within") != std::string::npos);
}

TEST_CASE("the HTML report is self-contained and holds one slice per slider stop", "[render]") {
  const Scene scene = load_scene_file(CAGECHECK_DATA_DIR "/paper/fig11-four-robots-closed.yaml");
  const VerifyReport v = verify(scene);
  REQUIRE(v.verdict == Verdict::Caged);
  // The star is symmetric under a half turn: its arcs cover [0, pi], shown once per half turn.
  REQUIRE(v.symmetry == 2);
  REQUIRE(v.arc_spans.size() == 2 * static_cast<std::size_t>(v.arcs));
  HtmlReportOptions options;
  options.max_slices = 9;
  const std::string html = html_report(scene, v, decentralized_test(scene), options);
  CHECK(count(html, "class=\"slice-view\"") == 9);  // theta = 0 and 8 arcs
  CHECK(html.find("id=\"verdict\" class=\"verdict caged\">caged<") != std::string::npos);
  CHECK(html.find("id=\"theta-slider\" min=\"0\" max=\"8\"") != std::string::npos);
  CHECK(count(html, "class=\"cage-evidence\"") == 1);
  CHECK(html.find(std::to_string(v.arcs) + " over a half turn") != std::string::npos);
  // The slider's count is of the spans round the circle, twice the arcs row's: it says so.
  CHECK(html.find("8 of " + std::to_string(v.arc_spans.size()) + " arcs round the circle shown") !=
        std::string::npos);
  CHECK(html.find("id=\"play\"") == std::string::npos);  // no witness to play
  CHECK(count(html, "<rect class=\"pair\"") == 4);       // one strip per neighbour pair
  // Nothing is fetched: no external script, style sheet, image or font.
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("url(http") == std::string::npos);
  CHECK(count(html, "http") == count(html, "http://www.w3.org/2000/svg"));
}

TEST_CASE("an escape's report carries the witness to animate", "[render]") {
  const Scene scene = scene_from(kSquareBetweenTwo);
  const VerifyReport v = verify(scene);
  REQUIRE(v.verdict == Verdict::Escapes);
  REQUIRE(v.witness);
  const std::string html = html_report(scene, v, decentralized_test(scene));
  CHECK(html.find("id=\"play\"") != std::string::npos);
  CHECK(html.find("\"witness\":[[") != std::string::npos);
  CHECK(count(html, "class=\"witness-path\"") == 1);
}

TEST_CASE("a start component too small to see gets a magnified inset", "[render]") {
  const Scene bar = load_scene_file(CAGECHECK_DATA_DIR "/examples/bar-rotation-bounded.yaml");
  CHECK(count(render_svg(bar, identity_rotation()), "class=\"inset\"") == 1);  // 0.28 wide in ~10
  CHECK(count(render_svg(scene_from(kSquareInFour), identity_rotation()), "class=\"inset\"") == 0);
}

// Issue 19, item 16: what the report draws must not mislead.
TEST_CASE("the report draws rotation limits as outlines behind the robots, bounds above the object",
          "[render]") {
  const Scene bar = load_scene_file(CAGECHECK_DATA_DIR "/examples/bar-rotation-bounded.yaml");
  const VerifyReport v = verify(bar);
  REQUIRE(v.verdict == Verdict::Caged);
  REQUIRE_FALSE(v.cage.value().full_turn);
  const std::string html = html_report(bar, v, decentralized_test(bar));
  const std::size_t limits = html.find("class=\"orientation-limits\"");
  const std::size_t first_robot = html.find("<circle", limits);
  const std::size_t object = html.find("id=\"object\"");
  const std::size_t bounds = html.find("class=\"cage-evidence\"");
  REQUIRE(limits != std::string::npos);
  REQUIRE(object != std::string::npos);
  REQUIRE(bounds != std::string::npos);
  CHECK(limits < first_robot);  // behind the robots
  CHECK(html.substr(limits, html.find("</g>", limits) - limits).find("fill=\"none\"") !=
        std::string::npos);
  CHECK(object < bounds);  // the displacement circles above the object
  CHECK(html.find("dashed brown outlines, behind the robots") != std::string::npos);
  // The start component (0.28 wide in a panel of about 10) gets the inset `render` has.
  CHECK(count(html, "class=\"inset\"") >= 1);
}

TEST_CASE("an immobilized report claims no displacement; an undecided one marks what is unresolved",
          "[render]") {
  const Scene held = load_scene_file(CAGECHECK_DATA_DIR "/examples/square-form-closure.yaml");
  const VerifyReport still = verify(held);
  REQUIRE(still.verdict == Verdict::Immobilized);
  const std::string page = html_report(held, still, decentralized_test(held));
  CHECK(page.find("between 0 and 0") == std::string::npos);
  CHECK(page.find("class=\"cage-evidence\"") == std::string::npos);
  CHECK(page.find("no motion at all") != std::string::npos);
  CHECK(page.find("class=\"inset\"") == std::string::npos);  // a point has nothing to magnify

  const Scene plate = load_scene_file(CAGECHECK_DATA_DIR "/regression/keyhole-plate.yaml");
  VerifyOptions few;
  few.max_arcs = 40;
  const VerifyReport open = verify(plate, few);
  REQUIRE(open.verdict == Verdict::Undecided);
  std::size_t unresolved = 0;
  for (const ArcSpan& a : open.arc_spans) unresolved += a.unresolved ? 1 : 0;
  CHECK(unresolved > 0);
  const std::string undecided = html_report(plate, open, decentralized_test(plate));
  CHECK(undecided.find("unresolved orientations</th><td>[") != std::string::npos);
  CHECK(undecided.find("id=\"unresolved-bar\"") != std::string::npos);
  CHECK(undecided.find("unresolved: the proofs still disagree here") != std::string::npos);
}

TEST_CASE("an escape's report has slices at the witness's orientations for the animation",
          "[render]") {
  const Scene bar = load_scene_file(CAGECHECK_DATA_DIR "/examples/bar-must-rotate-to-escape.yaml");
  const VerifyReport v = verify(bar);
  REQUIRE(v.verdict == Verdict::Escapes);
  const std::string html = html_report(bar, v, decentralized_test(bar));
  CHECK(count(html, "class=\"slice-view witness-slice\"") >= 2);
  CHECK(html.find("\"witness_slices\":[{") != std::string::npos);
}
