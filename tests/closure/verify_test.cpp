// verify: each verdict on hand-checked scenes, threshold semantics, rotation, witnesses,
// certified against sampled (issue 3, item 7). The validator on its own: witness/.
#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/io/witness_file.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/witness/witness_validator.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <atomic>
#include <cmath>

using namespace cagecheck;
using cagecheck::test::data_scene;

namespace {

VerifyReport run(const Scene& scene, std::optional<Rational> threshold = std::nullopt,
                 VerifyMode mode = VerifyMode::Certified) {
  VerifyOptions options;
  options.mode = mode;
  if (threshold) options.threshold = Threshold{threshold};
  options.time_limit = 300;
  return verify(scene, options);
}

double distance_from_start(const Scene& scene, const WitnessPose& pose) {
  return std::hypot(to_double(pose.position.x - scene.reference.x),
                    to_double(pose.position.y - scene.reference.y));
}

}  // namespace

TEST_CASE("annulus around a robot: caged for thresholds above sqrt(1/2)", "[verify][threshold]") {
  // One robot of radius 1/2 in the 2x2 hole of a 4x4 annulus: the reference point can move
  // exactly sqrt(1/2) at every orientation (the hole turns about the robot's centre).
  const Scene scene = data_scene("examples/annulus-robot-in-hole.yaml");
  const VerifyReport far = run(scene, Rational(1));
  REQUIRE(far.verdict == Verdict::Caged);
  CHECK(far.cage.value().full_turn);
  CHECK(far.cage.value().max_displacement_lower <= std::sqrt(0.5));
  CHECK(far.cage.value().max_displacement_upper >= std::sqrt(0.5));
  CHECK(far.cage.value().max_displacement_upper <= 1.0);
  // With no threshold the object is caged too (it cannot reach infinity).
  CHECK(run(scene).verdict == Verdict::Caged);
}

TEST_CASE("annulus around a robot: escapes below sqrt(1/2)", "[verify][threshold][witness]") {
  const Scene scene = data_scene("examples/annulus-robot-in-hole.yaml");
  const VerifyReport r = run(scene, Rational(7, 10));
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.witness);
  CHECK(distance_from_start(scene, r.witness->poses.back()) > 0.7);
  CHECK(validate_witness(scene, *r.witness, Rational(7, 10)).valid);
  // The same path does not reach a threshold of 0.71 (its end is at most sqrt(1/2) away).
  CHECK_FALSE(validate_witness(scene, *r.witness, Rational(71, 100)).valid);
}

TEST_CASE("annulus around a robot: caged at 0.75, close above sqrt(1/2)",
          "[verify][threshold][slow]") {
  const VerifyReport r = run(data_scene("examples/annulus-robot-in-hole.yaml"), Rational(3, 4));
  REQUIRE(r.verdict == Verdict::Caged);
  CHECK(r.cage.value().max_displacement_upper <= 0.75);
}

TEST_CASE("two robots: the square escapes along a validated witness", "[verify][witness]") {
  const Scene scene = data_scene("examples/square-two-robots.yaml");
  const VerifyReport r = run(scene);
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.witness);
  const EscapeWitness& w = *r.witness;
  CHECK(w.poses.front().position == scene.reference);
  CHECK(w.poses.front().theta == 0.0);
  CHECK(validate_witness(scene, w, std::nullopt).valid);
  // The square slides out between the two robots without turning; the proof found in the start
  // slice (its inner component is searched first) is a witness that never turns.
  for (const WitnessPose& p : w.poses) CHECK(p.theta == 0.0);
  // JSON round trip keeps the witness exact.
  const EscapeWitness back = witness_from_json(witness_json(w));
  REQUIRE(back.poses.size() == w.poses.size());
  CHECK(validate_witness(scene, back, std::nullopt).valid);
}

TEST_CASE("a straight slide decides simple escapes without any slice, as the slices do",
          "[verify][witness]") {
  const Scene two = data_scene("examples/square-two-robots.yaml");
  const VerifyReport quick = run(two);
  REQUIRE(quick.verdict == Verdict::Escapes);
  CHECK(quick.arcs == 0);
  CHECK(quick.reason.find("slides straight out") != std::string::npos);
  REQUIRE(quick.witness);
  CHECK(quick.witness->poses.size() == 2);
  CHECK(validate_witness(two, *quick.witness, std::nullopt).valid);
  VerifyOptions slices_only;
  slices_only.straight_slides = false;
  const VerifyReport slow = verify(two, slices_only);
  CHECK(slow.verdict == Verdict::Escapes);
  CHECK(slow.reason.find("slides straight out") == std::string::npos);
  // Where no straight way out exists, the shortcut changes nothing: a cage stays a cage, and an
  // escape that needs a turn is still found by the turn in place.
  for (const char* file :
       {"paper/fig11-four-robots-closed.yaml", "examples/bar-must-rotate-to-escape.yaml",
        "examples/annulus-robot-in-hole.yaml"}) {
    const Scene s = data_scene(file);
    INFO(file);
    const VerifyReport with = run(s);
    const VerifyReport without = verify(s, slices_only);
    CHECK(with.verdict == without.verdict);
    CHECK(with.reason.find("slides straight out") == std::string::npos);
  }
}

TEST_CASE("a robot penetrating the object at its pose makes the scene invalid", "[verify]") {
  const Scene scene = parse_scene(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [1.2, 0], radius: 0.5}
)",
                                  "p.yaml");
  const VerifyReport r = run(scene);
  CHECK(r.verdict == Verdict::Invalid);
  REQUIRE(r.penetrations.size() == 1);
  CHECK(r.penetrations[0].element == "robots[0]");
  CHECK(verdict_exit_code(r.verdict) == 2);
}

TEST_CASE("a cage in which the object spins freely", "[verify][rotation]") {
  const VerifyReport r = run(data_scene("paper/fig10-twenty-robots.yaml"));
  REQUIRE(r.verdict == Verdict::Caged);
  CHECK(r.cage.value().full_turn);
}

TEST_CASE("a cage that bounds the rotation", "[verify][rotation]") {
  const Scene bar = data_scene("examples/bar-rotation-bounded.yaml");
  // At the library's tolerance of 1 the bounds are the proof's own: the first partition (16
  // arcs of the circle; the bar is symmetric under a half turn, so 8 over [0, pi]) proves the
  // cage, and the reached run ends where the two arcs beside theta = 0 end.
  const VerifyReport r = run(bar);
  REQUIRE(r.verdict == Verdict::Caged);
  CHECK(r.symmetry == 2);
  CHECK(r.arcs == 8);
  CHECK_FALSE(r.cage.value().full_turn);
  CHECK(r.cage.value().orientation_min < 0);
  CHECK(r.cage.value().orientation_max > 0);
  CHECK(r.cage.value().orientation_max < 0.4);  // one arc of 2 pi / 16 each way, and a bit
  CHECK(r.cage.value().orientation_min > -0.4);
  // Tightened, the end arcs are split: a few degrees, as the robots allow, inside the proof's.
  VerifyOptions tight;
  tight.bounds_tolerance = 0.05;
  tight.time_limit = 300;
  const VerifyReport t = verify(bar, tight);
  REQUIRE(t.verdict == Verdict::Caged);
  CHECK(t.arcs > 8);
  CHECK_FALSE(t.cage.value().full_turn);
  CHECK(t.cage.value().orientation_max < 0.2);
  CHECK(t.cage.value().orientation_min > -0.2);
  CHECK(t.cage.value().orientation_max <= r.cage.value().orientation_max);
  CHECK(t.cage.value().orientation_min >= r.cage.value().orientation_min);
}

TEST_CASE("a long object that escapes only by rotating first", "[verify][rotation][witness]") {
  const Scene scene = data_scene("examples/bar-must-rotate-to-escape.yaml");
  const VerifyReport r = run(scene);
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.witness);
  // It has to turn well away from lying flat before it gets out.
  double largest_turn = 0;
  for (const WitnessPose& p : r.witness->poses)
    largest_turn = std::max(largest_turn, std::abs(p.theta));
  CHECK(largest_turn > 0.5);
  CHECK(validate_witness(scene, *r.witness, std::nullopt).valid);
  // The bar can turn in place at its start: the turn-then-slide plan proves the escape before
  // any arc graph is built.
  CHECK(r.arcs == 0);
  CHECK(r.reason.find("turns in place") != std::string::npos);
}

TEST_CASE("obstacles alone cage, and the witness respects them", "[verify][obstacles]") {
  // The square moves in [-1, 1]^2 at theta = 0 inside the box: farther than 1 is possible.
  const Scene scene = data_scene("examples/box-of-obstacles.json");
  CHECK(run(scene).verdict == Verdict::Caged);  // the file's threshold is 2
  const VerifyReport r = run(scene, Rational(1));
  REQUIRE(r.verdict == Verdict::Escapes);
  CHECK(validate_witness(scene, *r.witness, Rational(1)).valid);
}

TEST_CASE("certified and sampled modes agree on clear cases", "[verify][sampled]") {
  const Scene caged = data_scene("paper/fig10-twenty-robots.yaml");
  VerifyOptions every_5_degrees;
  every_5_degrees.mode = VerifyMode::Sampled;
  every_5_degrees.slices = 72;
  CHECK(verify(caged, every_5_degrees).verdict == Verdict::ClosedAtSamples);
  CHECK(run(caged).verdict == Verdict::Caged);
  const Scene open = data_scene("examples/square-two-robots.yaml");
  CHECK(run(open, std::nullopt, VerifyMode::Sampled).verdict == Verdict::OpenAtSamples);
  CHECK(run(open).verdict == Verdict::Escapes);
}

TEST_CASE("sampled mode misses an escape between its samples that certified mode proves",
          "[verify][sampled][slow]") {
  const Scene scene = data_scene("examples/sampling-misses-escape.yaml");
  VerifyOptions sampled;
  sampled.mode = VerifyMode::Sampled;
  sampled.slices = 72;
  CHECK(verify(scene, sampled).verdict == Verdict::ClosedAtSamples);
  const VerifyReport certified = run(scene);
  INFO(certified.reason);
  REQUIRE(certified.verdict == Verdict::Escapes);
  CHECK(validate_witness(scene, *certified.witness, std::nullopt).valid);
  // No straight passage between two robots is seen at any reachable orientation, so the
  // turn-then-slide plan does not apply: the proof comes from the refined arc graph.
  CHECK(certified.arcs > 32);
  CHECK(certified.reason.empty());
}

TEST_CASE("sampled mode may call a certified cage an escape: its links are not motions",
          "[verify][sampled]") {
  // The bar's rotation is bounded well below 90 degrees (certified elsewhere in this file), but
  // with 4 samples its slice at 90 degrees overlaps the start's component and is unbounded:
  // sampled mode links them and answers escapes. Why "certified caged implies no sampled escape"
  // is not a property (docs/testing.md).
  const Scene scene = data_scene("examples/bar-rotation-bounded.yaml");
  VerifyOptions sampled;
  sampled.mode = VerifyMode::Sampled;
  sampled.slices = 4;
  CHECK(verify(scene, sampled).verdict == Verdict::OpenAtSamples);
  sampled.slices = 36;
  CHECK(verify(scene, sampled).verdict == Verdict::ClosedAtSamples);
}

TEST_CASE("sampled claims have their own words and exit codes, never a proven verdict's",
          "[verify][sampled]") {
  // Issue 18: sampled mode exited 0, the code of a proven cage, for "closed at every sample".
  CHECK(std::string(verdict_name(Verdict::ClosedAtSamples)) == "closed-at-samples");
  CHECK(std::string(verdict_name(Verdict::OpenAtSamples)) == "open-at-samples");
  CHECK(verdict_exit_code(Verdict::ClosedAtSamples) == 5);
  CHECK(verdict_exit_code(Verdict::OpenAtSamples) == 6);
  VerifyOptions sampled;
  sampled.mode = VerifyMode::Sampled;
  sampled.slices = 36;
  for (const char* name : {"paper/fig10-twenty-robots.yaml", "examples/square-two-robots.yaml",
                           "examples/bar-rotation-bounded.yaml"}) {
    const Verdict v = verify(data_scene(name), sampled).verdict;
    INFO(name << ": " << verdict_name(v));
    CHECK(
        (v == Verdict::ClosedAtSamples || v == Verdict::OpenAtSamples || v == Verdict::Undecided));
  }
  const std::string json =
      verify_report_json(verify(data_scene("paper/fig10-twenty-robots.yaml"), sampled));
  CHECK(json.find("\"verdict\": \"closed-at-samples\"") != std::string::npos);
  CHECK(json.find("\"certified\": false") != std::string::npos);
}

TEST_CASE("an object touching a robot escapes by first translating away from it",
          "[verify][witness][contact]") {
  // Issue 18: a turn at a contact needs clearance the object lacks, and the inner start slice
  // covers the start, so no escape from a contact could be proven.
  const Scene scene = data_scene("regression/contact-bar-must-rotate.yaml");
  const Robot& touching = scene.robots.back();
  REQUIRE(touching.radius == Rational(1, 4));
  const VerifyReport r = run(scene);
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.witness);
  CHECK(validate_witness(scene, *r.witness, std::nullopt).valid);
  // The first leg is a translation at the file's orientation.
  REQUIRE(r.witness->poses.size() > 2);
  CHECK(r.witness->poses[1].rotation.cos == 1);
  CHECK(r.witness->poses[1].rotation.sin == 0);
  CHECK_FALSE(r.witness->poses[1].position == scene.reference);
  // Without the translation (the object turned in place at its pose first) it is rejected.
  EscapeWitness turned_first = *r.witness;
  turned_first.poses.erase(turned_first.poses.begin() + 1);
  turned_first.splits.erase(turned_first.splits.begin());
  for (WitnessPose& p : turned_first.poses) {
    if (&p == &turned_first.poses.front()) continue;
    if (!(p.rotation.cos == 1 && p.rotation.sin == 0)) break;
    p.position = scene.reference;  // the first translation, made at the pose, undone
  }
  CHECK_FALSE(validate_witness(scene, turned_first, std::nullopt).valid);
}

TEST_CASE("limits end in undecided with the reason", "[verify][limits]") {
  const Scene scene = data_scene("examples/annulus-robot-in-hole.yaml");
  VerifyOptions few;
  few.threshold = Threshold{Rational(70711, 100000)};
  // The annulus is symmetric under a quarter turn: its arcs cover [0, pi / 2], and 512 of them
  // prove this threshold, 5 millionths above the reach sqrt(1/2); 8 do not.
  few.max_arcs = 8;
  const VerifyReport r = verify(scene, few);
  CHECK(r.verdict == Verdict::Undecided);
  CHECK(r.reason.find("arc limit") != std::string::npos);
  CHECK(r.unresolved.value().finest_arc > 0);
  VerifyOptions hurried;
  hurried.threshold = Threshold{Rational(3, 4)};
  hurried.time_limit = 0;
  const VerifyReport t = verify(scene, hurried);
  CHECK(t.verdict == Verdict::Undecided);
  CHECK(t.reason.find("time limit") != std::string::npos);
}

TEST_CASE("the JSON report carries the contract keys", "[verify][report]") {
  const Scene scene = data_scene("examples/square-two-robots.yaml");
  const std::string json = verify_report_json(run(scene));
  for (const char* key :
       {"\"verdict\": \"escapes\"", "\"reference\"", "\"arcs\"", "\"seconds\"", "\"witness\""}) {
    INFO(key);
    CHECK(json.find(key) != std::string::npos);
  }
  const std::string caged = verify_report_json(run(data_scene("paper/fig10-twenty-robots.yaml")));
  for (const char* key :
       {"\"orientations\"", "\"full_turn\"", "\"max_displacement\"", "\"lower\"", "\"upper\""}) {
    INFO(key);
    CHECK(caged.find(key) != std::string::npos);
  }
}

TEST_CASE("six touching robots in form closure immobilize a square", "[verify][immobilized]") {
  const VerifyReport r = run(data_scene("examples/square-form-closure.yaml"));
  CHECK(r.verdict == Verdict::Immobilized);
  CHECK(verdict_exit_code(r.verdict) == 4);
  CHECK(r.cage.value().max_displacement_upper == 0.0);
}

TEST_CASE("an object that cannot translate but may turn is not called immobilized",
          "[verify][immobilized]") {
  // Four robots at the side midpoints hold the square only to second order: caged, not proven
  // immobilized.
  const VerifyReport held = run(data_scene("examples/square-four-touching.yaml"));
  CHECK(held.verdict == Verdict::Caged);
  CHECK(held.reason.find("cannot translate") != std::string::npos);
  // A disc of radius 1 filling the 2x2 hole of an annulus: no translation at all, but the annulus
  // spins about it freely. Caged with a full turn; calling it immobilized would be wrong.
  const Scene spinning = parse_scene(R"(object:
  vertices: [[-2,-2],[2,-2],[2,2],[-2,2]]
  holes: [[[-1,-1],[1,-1],[1,1],[-1,1]]]
robots:
  - {center: [0, 0], radius: 1}
)",
                                     "spin.yaml");
  const VerifyReport spins = run(spinning);
  CHECK(spins.verdict == Verdict::Caged);
  CHECK(spins.cage.value().full_turn);
  // A pinwheel of four contacts whose moments all have one sign lets the square turn one way:
  // no first-order immobility.
  const Scene pinwheel = parse_scene(R"(object: {vertices: [[-1,-1],[1,-1],[1,1],[-1,1]]}
robots:
  - {center: [1.5, 0.5], radius: 0.5}
  - {center: [-0.5, 1.5], radius: 0.5}
  - {center: [-1.5, -0.5], radius: 0.5}
  - {center: [0.5, -1.5], radius: 0.5}
)",
                                     "pinwheel.yaml");
  CHECK(run(pinwheel).verdict != Verdict::Immobilized);
}

TEST_CASE("a hexagon 1% narrower than the gaps escapes, 1% wider is caged",
          "[verify][decisive][slow]") {
  for (int n : {3, 6}) {
    INFO("n = " << n);
    const Scene open = hexagon_ring_scene(n, 1.01);
    const VerifyReport out = run(open);
    CHECK(out.verdict == Verdict::Escapes);
    if (out.witness) CHECK(validate_witness(open, *out.witness, std::nullopt).valid);
    CHECK(run(hexagon_ring_scene(n, 0.99)).verdict == Verdict::Caged);
  }
}

TEST_CASE("a hexagon 0.01% narrower than the gaps escapes: a turn to its flats, then the slide",
          "[verify][decisive]") {
  // The hexagon's width grows by about the angle away from its flats: it fits through gaps
  // 1.0001 times its width only within about 0.01 degree of them, between the turn plan's
  // samples (every 0.1 degree); the orientations that align a side with a chord find it.
  for (int n : {4, 8, 16}) {
    INFO("n = " << n);
    const Scene open = hexagon_ring_scene(n, 1.0001);
    const VerifyReport out = run(open);
    REQUIRE(out.verdict == Verdict::Escapes);
    CHECK(out.arcs == 0);  // found by the shortcuts, before any arc graph
    CHECK(validate_witness(open, out.witness.value(), std::nullopt).valid);
    // At its start orientation (0.05 rad off the flats) the hexagon does not fit: it turned.
    CHECK(std::abs(out.witness->poses.back().theta) > 1e-3);
  }
}

TEST_CASE("a turn about a peg with 1% clearance is proven by the arc graph alone",
          "[verify][threshold][rotation]") {
  // The plate's reference point gets beyond the threshold only after a turn about the peg (its
  // translations alone reach 0.3): the outer graph's escaping components lie far from the
  // start's orientation,
  // and the way there crosses arcs whose reached components are bounded. Refinement splits
  // every arc the outer graph reaches (docs/theory.md, "Order"); splitting only those with an
  // escaping component left the way coarse, and the proof undecided at 16384 arcs.
  const Scene peg = data_scene("regression/peg-in-square-hole.yaml");
  VerifyOptions proof_alone;
  proof_alone.sampled_escapes = false;
  proof_alone.time_limit = 300;
  const VerifyReport out = verify(peg, proof_alone);
  REQUIRE(out.verdict == Verdict::Escapes);
  CHECK(out.arcs > 0);
  CHECK(out.arcs <= 2048);
  CHECK(out.reason.find("sampling planner") == std::string::npos);
  REQUIRE(out.witness);
  CHECK(validate_witness(peg, *out.witness, peg.threshold).valid);
  // A turn, not a slide: the escape found turns the plate by about 80 degrees.
  CHECK(std::abs(out.witness->poses.back().theta) > 1.0);
}

TEST_CASE("the cage window proves the cages whole slices prove, within a box", "[verify][window]") {
  VerifyOptions whole;
  whole.cage_window = false;
  whole.time_limit = 300;
  int windowed = 0;
  for (const char* file :
       {"paper/fig10-twenty-robots.yaml", "paper/fig11-four-robots-closed.yaml",
        "examples/bar-rotation-bounded.yaml", "examples/square-four-touching.yaml"}) {
    const Scene s = data_scene(file);
    INFO(file);
    const VerifyReport boxed = run(s);
    const VerifyReport plain = verify(s, whole);
    REQUIRE(boxed.verdict == Verdict::Caged);
    REQUIRE(plain.verdict == Verdict::Caged);
    CHECK(plain.cage.value().window == 0);
    // Both are upper bounds on the same displacement, the start slice gives both lower bounds.
    CHECK(boxed.cage.value().max_displacement_lower == plain.cage.value().max_displacement_lower);
    CHECK(boxed.cage.value().max_displacement_upper >= boxed.cage.value().max_displacement_lower);
    if (boxed.cage.value().window > 0) {
      ++windowed;
      CHECK(boxed.cage.value().max_displacement_upper <
            boxed.cage.value().window * std::sqrt(2.0));  // inside the box
    }
  }
  CHECK(windowed >= 2);  // the window does prove formations around the object
  // Escapes are never proven caged by the window: everything outside the box counts as free.
  for (const char* file :
       {"examples/bar-must-rotate-to-escape.yaml", "paper/fig11-four-robots-searching.yaml"}) {
    INFO(file);
    CHECK(run(data_scene(file)).verdict == Verdict::Escapes);
  }
}

TEST_CASE("an object wedged so that only a turn releases it escapes by turning first",
          "[contact][slow]") {
  // Issue 18, item 7: four contacts whose normals block every translation; a counter-clockwise
  // turn moves each apart. Undecided at 4096 arcs before the validator's exact contact rule.
  // About 10 s in Release (the first run refines to its arc limit before the turn is tried): a
  // time limit that cannot decide the verdict, and [slow], out of the sanitizer run.
  const Scene scene = load_scene_file(CAGECHECK_DATA_DIR "/regression/wedged-bar-turns-free.yaml");
  VerifyOptions options;
  options.time_limit = 3600;
  const VerifyReport r = verify(scene, options);
  REQUIRE(r.verdict == Verdict::Escapes);
  REQUIRE(r.witness);
  const EscapeWitness& w = *r.witness;
  REQUIRE(w.poses.size() >= 3);
  CHECK(w.poses[1].position == scene.reference);  // the first leg turns in place
  CHECK(w.poses[1].rotation.sin != 0);
  CHECK(r.reason.find("first turn") != std::string::npos);
  CHECK(validate_witness(scene, w, std::nullopt).valid);
  // The turn alone is a valid path: by the exact contact rule, since the general turn rule
  // (clearance r + rho * dphi at its ends) cannot accept a turn that starts touching.
  EscapeWitness turn;
  turn.poses = {w.poses[0], w.poses[1]};
  turn.splits = {w.splits[0]};
  CHECK(WitnessValidator(scene, std::nullopt).check_path(turn).valid);
}

TEST_CASE("a stop flag ends verify at once, undecided with the reason 'stopped'",
          "[verify][stop]") {
  // The near-critical hexagon ring would take a second or more; the flag is set before the call.
  const Scene scene = hexagon_ring_scene(4, 0.995);
  std::atomic<bool> stop{true};
  VerifyOptions options;
  options.stop = &stop;
  const VerifyReport r = verify(scene, options);
  CHECK(r.verdict == Verdict::Undecided);
  CHECK(r.reason == "stopped");
  // Unset, the same call decides.
  stop = false;
  CHECK(verify(scene, options).verdict == Verdict::Caged);
}

TEST_CASE("the pause for a first turn holds only a start that cannot translate",
          "[verify][contact]") {
  // A robot of radius 1/2 in the 2x2 hole of a plate, held by a threshold a ten-thousandth above
  // its reach (tools/bench/decisiveness_bench.cpp): it needs more than 16 arcs (64), and its start
  // translates, so a pause at 16 arcs must not stop it.
  const Scene hole = parse_scene(
      "object:\n  vertices: [[-3,-3],[3,-3],[3,3],[-3,3]]\n"
      "  holes: [[[-1,-1],[-1,1],[1,1],[1,-1]]]\n  reference: [0, 0]\n"
      "robots: [{center: [0, 0], radius: \"1/2\"}]\nthreshold: 0.70717749\n",
      "hole.yaml");
  VerifyOptions options;
  options.time_limit = 3600;  // the arcs decide, not the machine
  options.contact_turn_arcs = 16;
  const VerifyReport r = verify(hole, options);
  CHECK(r.verdict == Verdict::Caged);
  CHECK(r.arcs > 16);
}

TEST_CASE("a paused run whose turns prove nothing goes on and turns again at its limit",
          "[verify][contact][slow]") {
  // The wedged bar escapes only by a first turn, and its turned scene needs 128 arcs: held to a
  // pause of 16 the turns prove nothing, the run goes on to its limit of 256 without the pause,
  // ends in contact again, and the turns at the full limit find the escape.
  const Scene scene = load_scene_file(CAGECHECK_DATA_DIR "/regression/wedged-bar-turns-free.yaml");
  VerifyOptions options;
  options.time_limit = 3600;
  options.contact_turn_arcs = 16;
  options.max_arcs = 256;
  const VerifyReport r = verify(scene, options);
  REQUIRE(r.verdict == Verdict::Escapes);
  CHECK(r.reason.find("first turn") != std::string::npos);
  CHECK(validate_witness(scene, *r.witness, std::nullopt).valid);
  // Held to 16 arcs everywhere (no pause can help then), the same scene stays undecided.
  options.max_arcs = 16;
  CHECK(verify(scene, options).verdict == Verdict::Undecided);
}
