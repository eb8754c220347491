// Self-consistency against an independent search (issue 18): OMPL's RRT-Connect, planning with the
// baselines' floating-point collision test, finds escape paths that become exact witnesses
// (tools/bench/rrt_witness.*); any that passes the validator proves an escape, so `verify` must
// never call that scene caged. The thin-obstacle scenes at coarse arcs are where a wrong outer
// model once did (data/regression/keyhole-plate.yaml).
#include "support/property_support.hpp"

#include "pose_checker.hpp"
#include "rrt_witness.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

#include <cmath>

using namespace cagecheck;
using namespace cagecheck::bench;
using cagecheck::testing::property;

namespace {

// The first validated RRT witness over a few seeds.
std::optional<EscapeWitness> rrt_witness(const Scene& scene, double clearance, double budget,
                                         int seeds) {
  for (int seed = 1; seed <= seeds; ++seed) {
    if (auto w = rrt_escape_witness(scene, clearance, budget, static_cast<std::uint32_t>(seed)))
      return w;
  }
  return std::nullopt;
}

// Coarse arcs, few of them: where the outer model's epsilon exceeds the thin obstacles' width.
VerifyReport coarse_verify(const Scene& scene, int initial_arcs) {
  VerifyOptions options;
  options.initial_arcs = initial_arcs;
  options.max_arcs = 4 * initial_arcs;
  options.time_limit = 120;
  return verify(scene, options);
}

}  // namespace

TEST_CASE("RRT-Connect's paths become validated witnesses on the escapes of issue 18",
          "[rrt][witness][slow]") {
  for (const auto& [name, clearance] :
       {std::pair<const char*, double>{"regression/keyhole-plate.yaml", 0.02},
        {"regression/peg-in-square-hole-decidable.yaml", 0.04},
        {"regression/thin-seed18-14612-triangle-peg.yaml", 0.02},
        {"examples/bar-must-rotate-to-escape.yaml", 0.02}}) {
    INFO(name);
    const Scene scene = cagecheck::test::data_scene(name);
    const std::optional<EscapeWitness> w = rrt_witness(scene, clearance, 20, 3);
    REQUIRE(w.has_value());
    CHECK(validate_witness(scene, *w, scene.threshold).valid);
    CHECK(w->poses.size() > 2);
    // And verify agrees at coarse arcs: whatever it cannot decide there, it never calls caged.
    for (int arcs : {8, 16, 32}) CHECK(coarse_verify(scene, arcs).verdict != Verdict::Caged);
  }
}

TEST_CASE("a witness from a path through a robot fails validation", "[rrt][witness]") {
  // The converter checks nothing: a straight path through a robot must be caught by the validator.
  const Scene scene = cagecheck::test::data_scene("examples/square-four-robots.yaml");
  const std::vector<PlannedPose> path{{0, 0, 0}, {5, 0, 0}};
  const EscapeWitness w = witness_from_path(scene, path, 0.1, 0.01);
  CHECK(w.poses.size() > 10);
  CHECK_FALSE(validate_witness(scene, w, scene.threshold).valid);
}

TEST_CASE("properties: verify never cages what RRT-Connect escapes from", "[property][rrt]") {
  property("no cage at coarse arcs where an RRT-Connect witness validates, on thin obstacles", 10,
           [] {
             const Scene scene =
                 generate_scene("thin", 18, *rc::gen::inRange<std::uint64_t>(0, 1000000));
             const int arcs = *rc::gen::element(8, 16, 32);
             const VerifyReport r = coarse_verify(scene, arcs);
             RC_ASSERT(r.reason.find("internal error") == std::string::npos);
             RC_CLASSIFY(r.verdict == Verdict::Caged, "caged");
             if (r.verdict != Verdict::Caged) return;
             // Clearance a two-hundredth of the object's radius: the family's channels and holes
             // mostly leave more (too much only makes the search miss an escape: no claim either
             // way).
             const double clearance = PoseChecker(scene).rho() / 200;
             const std::optional<EscapeWitness> w = rrt_witness(scene, clearance, 2.0, 1);
             RC_ASSERT(!w.has_value());
           });
}
