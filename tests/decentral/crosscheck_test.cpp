// The cross-check of the decentralized test against verify (docs/crosscheck.md): the kept
// counterexamples counted right, disagreements shrunk to what matters.
#include <cagecheck/decentral/crosscheck.hpp>
#include <cagecheck/io/crosscheck_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace cagecheck;

TEST_CASE("cross-check counts the kept counterexamples right", "[crosscheck]") {
  CrosscheckOptions options;
  options.verify.time_limit = 120;
  const std::string dir = std::string(CAGECHECK_DATA_DIR) + "/crosscheck/";
  const CrosscheckRecord false_closure =
      crosscheck_scene(load_scene_file(dir + "false-closure-nonconvex-seed1-26.yaml"), options);
  CHECK(false_closure.false_closure());
  CHECK_FALSE(false_closure.missed_closure());
  const CrosscheckRecord missed =
      crosscheck_scene(load_scene_file(dir + "missed-closure-holed-seed1-21.yaml"), options);
  CHECK(missed.missed_closure());
  ConfusionMatrix m;
  m.add(false_closure);
  m.add(missed);
  CHECK(m.count[0][1] == 1);  // decentralized closed, exact escapes
  CHECK(m.count[1][0] == 1);  // decentralized open, exact caged
  CHECK(m.total() == 2);
  CHECK(m.text().find("false closures: 1 of 1") != std::string::npos);
  // Its line carries the arcs' period, as verify's JSON does.
  const std::string line = crosscheck_line_json(26, "nonconvex", false_closure, nullptr, {});
  CHECK(line.find("\"symmetry\":" + std::to_string(false_closure.exact.symmetry)) !=
        std::string::npos);
}

TEST_CASE("the tally lists disagreements in the scenes' order, not the finishing order",
          "[crosscheck]") {
  // Worker processes finish in any order (a CI run listed #27 before #24); the text report must
  // be the same for the same scenes.
  // One line as a worker writes it (crosscheck_line_json), for scene `index` named "#index".
  auto line = [](int index) {
    std::ostringstream s;
    s << R"({"index":)" << index << R"(,"name":"#)" << index
      << R"(","decentral":"open","exact":"caged","preconditions_met":true,)"
      << R"("disagreement":"missed-closure"})";
    return s.str();
  };
  CrosscheckTally finishing_order;
  CrosscheckTally scene_order;
  for (int index : {27, 3, 24, 10}) CHECK_FALSE(finishing_order.add_line(line(index)));
  for (int index : {3, 10, 24, 27}) CHECK_FALSE(scene_order.add_line(line(index)));
  const std::string text = finishing_order.text();
  CHECK(text == scene_order.text());
  CHECK(text.find("missed-closure: #3\n") < text.find("missed-closure: #10\n"));
  CHECK(text.find("missed-closure: #24\n") < text.find("missed-closure: #27\n"));
}

TEST_CASE("a disagreement shrinks to the robots that matter", "[crosscheck][shrink]") {
  Scene scene = load_scene_file(std::string(CAGECHECK_DATA_DIR) +
                                "/crosscheck/missed-closure-holed-seed1-21.yaml");
  const std::size_t kept = scene.robots.size();
  // Robots far away change neither verdict: shrinking removes them again.
  for (int k = 0; k < 3; ++k)
    scene.robots.push_back(Robot{Point2{Rational(10 + 3 * k), Rational(-7)}, Rational(1, 2)});
  CrosscheckOptions options;
  options.verify.time_limit = 60;
  const ShrunkDisagreement small = shrink_disagreement(scene, options);
  CHECK(small.scene.robots.size() <= kept);
  CHECK(small.record.missed_closure());
  CHECK(crosscheck_scene(small.scene, options).missed_closure());
}

TEST_CASE("a disagreement shrinks to the walls that matter", "[crosscheck][shrink]") {
  // Two robots and two walls cage the pentagon, and the test cannot see the walls; a third wall
  // far away changes neither verdict, so shrinking removes it and keeps the two that make the cage.
  const std::string file = "/crosscheck/missed-closure-obstacles-seed1-89.yaml";
  Scene scene = load_scene_file(std::string(CAGECHECK_DATA_DIR) + file);
  REQUIRE(scene.obstacles.size() == 2);
  const Ring far_wall{Point2{Rational(20), Rational(20)}, Point2{Rational(21), Rational(20)},
                      Point2{Rational(21), Rational(21)}, Point2{Rational(20), Rational(21)}};
  scene.obstacles.insert(scene.obstacles.begin(), Obstacle{far_wall});
  CrosscheckOptions options;
  options.verify.time_limit = 60;
  const ShrunkDisagreement small = shrink_disagreement(scene, options);
  CHECK(small.record.missed_closure());
  CHECK(small.scene.robots.size() == 2);
  REQUIRE(small.scene.obstacles.size() == 2);
  CHECK(small.scene.obstacles[0].vertices.front().x < Rational(20));
  CHECK(small.scene.obstacles[1].vertices.front().x < Rational(20));
}
