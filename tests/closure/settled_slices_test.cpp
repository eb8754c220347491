// Settled slices (ArcGraph's drop_settled, ArcSlices::drop_geometry; docs/theory.md "Order",
// memory): a slice whose links to both neighbouring arcs are known gives up its arrangement and
// keeps its components' summaries. Searching again must need none of the dropped arrangements and
// reach the same nodes; a split beside a dropped slice rebuilds it, and the rebuilt slice must be
// the one the kept links name (ArcSlices checks its summary); `verify` must report the same with
// and without dropping.
#include "closure/arc_graph.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>

#include "support/data_scene.hpp"

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::test::data_scene;

namespace {

std::vector<std::pair<std::size_t, std::size_t>> node_list(const ArcSearch& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const ArcNode& n : s.nodes) out.emplace_back(n.arc, n.component);
  return out;
}

}  // namespace

TEST_CASE("settled slices drop their arrangements, searches need none of them, splits rebuild",
          "[settled]") {
  const Scene scene = hexagon_ring_scene(6, 0.99);
  const SliceBuilder builder(scene);
  ArcPartition partition(builder.rho(), 16);
  partition.cover_circle();
  Deadline deadline;
  const KPoint start = to_kernel(scene.reference);
  ArcSlices slices(scene, builder, partition, start, std::nullopt, deadline, 32);
  ArcGraph graph(partition, slices, deadline, true, true);

  const ArcSearch first = graph.search(ArcModel::Outer, start, ArcGraph::Extent::Everything);
  REQUIRE(first.start_found);
  const std::set<std::size_t> reached = first.arcs();
  REQUIRE(reached.size() >= 4);
  const std::vector<std::size_t> beside_start = partition.neighbours(0);
  std::size_t dropped = 0;
  for (std::size_t arc : partition.order()) {
    const bool beside =
        std::find(beside_start.begin(), beside_start.end(), arc) != beside_start.end();
    if (beside) CHECK(slices.holds(arc, ArcModel::Outer));
    // Searched through everything: a reached arc knows the links to both its neighbours.
    if (!beside && reached.count(arc)) CHECK_FALSE(slices.holds(arc, ArcModel::Outer));
    if (!slices.holds(arc, ArcModel::Outer)) ++dropped;
  }
  CHECK(dropped >= reached.size() - 2);

  // The same search again reads only summaries and kept links.
  const ArcSearch again = graph.search(ArcModel::Outer, start, ArcGraph::Extent::Everything);
  CHECK(node_list(again) == node_list(first));
  CHECK(again.escaping_node == first.escaping_node);
  CHECK(slices.rebuilt() == 0);

  // Split one reached arc away from the start: its neighbours were dropped and are rebuilt for
  // the links to its halves; the search still proves what it did.
  std::size_t split = 0;
  for (std::size_t arc : reached) {
    if (std::find(beside_start.begin(), beside_start.end(), arc) == beside_start.end()) {
      split = arc;
      break;
    }
  }
  REQUIRE(split != 0);
  slices.release(split);
  partition.split({split});
  graph.forget({split});
  const ArcSearch after = graph.search(ArcModel::Outer, start, ArcGraph::Extent::Everything);
  CHECK(slices.rebuilt() >= 1);
  CHECK(slices.rebuilt() <= 2);
  CHECK(after.start_found);
  CHECK((after.escaping_node < 0) == (first.escaping_node < 0));
  // A dropped slice handed out again is whole: as many components as its summary.
  const std::size_t rebuilt = slices.rebuilt();
  for (std::size_t arc : partition.order()) {
    if (slices.holds(arc, ArcModel::Outer)) continue;
    const ArcSlice& s = slices.slice(arc, ArcModel::Outer);
    CHECK(s.arrangement.component_count() == slices.summary(arc, ArcModel::Outer).escaping.size());
    CHECK(slices.rebuilt() == rebuilt + 1);
    break;
  }
}

TEST_CASE("verify reports the same with and without dropping settled slices",
          "[settled][verify][slow]") {
  struct Case {
    const char* label;
    Scene scene;
    double bounds_tolerance;
  };
  const std::vector<Case> cases{
      // a cage proven after many rounds of leaks
      {"4 robots, 0.999", hexagon_ring_scene(4, 0.999), 1.0},
      // bounds tightened after the proof
      {"6 robots, 0.98", hexagon_ring_scene(6, 0.98), 0.05},
      {"fig10", data_scene("paper/fig10-twenty-robots.yaml"), 0.05},
      {"bar", data_scene("examples/bar-rotation-bounded.yaml"), 0.05},
      // escapes through the inner graph (a witness through rebuilt slices)
      {"contact bar", data_scene("regression/contact-bar-must-rotate.yaml"), 1.0},
      {"keyhole plate", data_scene("regression/keyhole-plate.yaml"), 1.0},
  };
  for (const Case& c : cases) {
    INFO(c.label);
    VerifyOptions keep;
    keep.time_limit = 300;
    keep.bounds_tolerance = c.bounds_tolerance;
    keep.drop_settled_slices = false;
    VerifyOptions drop = keep;
    drop.drop_settled_slices = true;
    const VerifyReport a = verify(c.scene, keep);
    const VerifyReport b = verify(c.scene, drop);
    REQUIRE(a.verdict != Verdict::Undecided);
    CHECK(b.verdict == a.verdict);
    CHECK(b.arcs == a.arcs);
    CHECK(b.disc_vertices == a.disc_vertices);
    CHECK(b.reason == a.reason);
    CHECK(b.cage.has_value() == a.cage.has_value());
    if (a.cage && b.cage) {
      CHECK(b.cage->max_displacement_upper == a.cage->max_displacement_upper);
      CHECK(b.cage->max_displacement_lower == a.cage->max_displacement_lower);
      CHECK(b.cage->orientation_min == a.cage->orientation_min);
      CHECK(b.cage->orientation_max == a.cage->orientation_max);
      CHECK(b.cage->bounds_gap == a.cage->bounds_gap);
    }
    if (a.verdict == Verdict::Escapes) CHECK(a.arcs > 0);  // found by the inner graph
    CHECK(b.witness.has_value() == a.witness.has_value());
    if (a.witness && b.witness) CHECK(b.witness->poses.size() == a.witness->poses.size());
  }
}
