// Pictures of a cage's quality (issue 21): the margin's, the energy's and the trajectory's
// evidence drawn as the reports say, and pages whose ids stay unique with several pictures on
// them (a repeated id would point a clip path or the animation at the wrong drawing).
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/render/html_report.hpp>
#include <cagecheck/render/quality_pictures.hpp>
#include <cagecheck/render/trajectory_page.hpp>

#include <catch2/catch.hpp>

#include "support/hand_checked_scenes.hpp"

#include <regex>
#include <set>
#include <string>
#include <vector>

using namespace cagecheck;
using cagecheck::test::kSquareInFour;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The r attributes of the circles carrying `cls`, in pixels.
std::vector<double> circle_radii(const std::string& svg, const std::string& cls) {
  std::vector<double> out;
  const std::regex circle("<circle [^>]*r=\"([0-9.]+)\" class=\"" + cls + "\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator();
       ++it)
    out.push_back(std::stod((*it)[1]));
  return out;
}

Scene ring_of_four() {
  return load_scene_file(CAGECHECK_DATA_DIR "/examples/square-ring-of-four.yaml");
}

// Every id="..." of the page, and whether one repeats.
bool ids_unique(const std::string& html) {
  std::set<std::string> seen;
  const std::regex id(" id=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id); it != std::sregex_iterator();
       ++it) {
    if (!seen.insert((*it)[1]).second) return false;
  }
  return !seen.empty();
}

// A margin report made by hand for the ring of four (margin 0.2322): the ring shrunk by 1/10
// (verified caged), and robot 0 moved out by 1 (its gaps to its neighbours grow to 2.30 > the
// square's side 2: verify proves the escape the test requires).
MarginReport hand_margin(const Scene& scene) {
  MarginReport r;
  r.verdict = Verdict::Caged;
  r.lower = Rational(1, 10);
  r.lower_proof = verify(shrunk_robots(scene, *r.lower));
  Scene moved = scene;
  moved.robots[0].center.x += Rational(1);
  const VerifyReport escape = verify(moved);
  if (escape.verdict == Verdict::Escapes) {
    r.upper = Rational(1);
    r.breaking = moved;
    r.witness = escape.witness;
  }
  return r;
}

}  // namespace

TEST_CASE("the margin's pictures: shrunk robots inside the file's, dashed; the breaking move",
          "[render][quality]") {
  const Scene scene = ring_of_four();
  const MarginReport r = hand_margin(scene);
  REQUIRE(r.lower_proof.verdict == Verdict::Caged);
  REQUIRE(r.breaking);
  const std::string lower = margin_lower_svg(scene, r);
  const std::vector<double> drawn = circle_radii(lower, "robot");
  const std::vector<double> file = circle_radii(lower, "outline");
  REQUIRE(drawn.size() == 4);
  REQUIRE(file.size() == 4);
  // Radius 0.9 against 1, in the same panel's pixels.
  CHECK(drawn[0] == Approx(file[0] * 0.9).epsilon(0.02));
  CHECK(lower.find("margin at least 0.1 (exact 1/10)") != std::string::npos);

  const std::string breaking = margin_breaking_svg(scene, r);
  CHECK(count(breaking, "class=\"outline\"") == 4);
  CHECK(breaking.find("class=\"witness-path\"") != std::string::npos);

  MarginReport none;
  CHECK(margin_lower_svg(scene, none).empty());
  CHECK(margin_breaking_svg(scene, none).empty());
  CHECK(escape_clearance_svg(scene, none).empty());
}

TEST_CASE("the energy's picture outlines the highest pose of its escape", "[render][quality]") {
  const Scene well = load_scene_file(CAGECHECK_DATA_DIR "/examples/square-in-a-well.yaml");
  const EnergyReport e = escape_energy(well);
  REQUIRE(e.witness);
  PictureOptions o;
  o.id_prefix = "energy-";
  const std::string svg = energy_escape_svg(well, e, o);
  CHECK(svg.find("id=\"energy-highlight-pose\"") != std::string::npos);
  CHECK(svg.find("id=\"energy-object\"") != std::string::npos);
  CHECK(svg.find("clip-path=\"url(#energy-world-clip)\"") != std::string::npos);
  CHECK(svg.find("highest pose: rise 2.0") != std::string::npos);  // walls 2 high
  EnergyReport caged;
  caged.infinite = true;
  CHECK(energy_escape_svg(well, caged).empty());
}

TEST_CASE("a report with the quality sections keeps its ids unique", "[render][quality]") {
  const Scene scene = ring_of_four();
  ReportQuality q;
  q.margin = hand_margin(scene);
  const std::string page =
      html_report(scene, verify(scene), decentralized_test(scene), HtmlReportOptions{}, q);
  CHECK(page.find("<h2>Robustness margin</h2>") != std::string::npos);
  CHECK(page.find("id=\"margin-lower\"") != std::string::npos);
  CHECK(page.find("id=\"margin-breaking\"") != std::string::npos);
  CHECK(page.find("<?xml") == std::string::npos);  // pictures inline, not as documents
  CHECK(page.find("Escape energy") == std::string::npos);
  CHECK(ids_unique(page));
  // The page's own world view keeps the ids its script reads.
  CHECK(count(page, "id=\"object\"") == 1);

  const Scene well = load_scene_file(CAGECHECK_DATA_DIR "/examples/square-in-a-well.yaml");
  ReportQuality e;
  e.energy = escape_energy(well);
  const std::string energy_page =
      html_report(well, verify(well), decentralized_test(well), HtmlReportOptions{}, e);
  CHECK(energy_page.find("<h2>Escape energy</h2>") != std::string::npos);
  CHECK(energy_page.find("id=\"energy-escape\"") != std::string::npos);
  CHECK(ids_unique(energy_page));
}

TEST_CASE("a trajectory's strip has one mark per frame and one bar per interval", "[render][sim]") {
  const Scene scene = parse_scene(kSquareInFour, "ring.yaml");
  Trajectory t;
  std::vector<FrameVerdict> verdicts(4);
  const Verdict frames[] = {Verdict::Escapes, Verdict::Caged, Verdict::Caged, Verdict::Undecided};
  const IntervalVerdict intervals[] = {IntervalVerdict::Lost, IntervalVerdict::CagedThroughout,
                                       IntervalVerdict::NotProven};
  for (int k = 0; k < 4; ++k) {
    SimFrame f;
    f.step = 10 * k;
    f.time = 0.5 * k;
    f.scene = scene;
    t.frames.push_back(f);
    verdicts[k].verdict = frames[k];
    if (k < 3) {
      IntervalCheck i;
      i.verdict = intervals[k];
      verdicts[k].interval = i;
    }
  }
  const TrajectoryCheck check = check_trajectory(t, verdicts);
  REQUIRE(check.first_caged == std::size_t{1});
  const std::string strip = trajectory_strip_svg(t, verdicts, check);
  CHECK(count(strip, "<rect class=\"frame\"") == 4);
  CHECK(count(strip, "<rect class=\"interval\"") == 3);
  CHECK(count(strip, "data-verdict=\"caged throughout\"") == 1);
  CHECK(count(strip, "data-verdict=\"lost\"") == 1);
  CHECK(count(strip, "data-verdict=\"not proven\"") == 1);
  CHECK(count(strip, "data-verdict=\"undecided\"") == 1);
  CHECK(strip.find("first proven: frame 1") != std::string::npos);

  const std::string page = trajectory_report_html("t.traj", t, verdicts, check);
  CHECK(page.find("id=\"trajectory-strip\"") != std::string::npos);
  CHECK(page.find("id=\"frame-1\"") != std::string::npos);  // where closure is first proven
  CHECK(page.find("id=\"frame-3\"") != std::string::npos);  // the last frame
  CHECK(ids_unique(page));
}
