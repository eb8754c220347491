// When the proof machinery contradicts itself (docs/theory.md, "When the proof contradicts
// itself"): each such path ends in an internal error or stays on the conservative side, never in
// a verdict. The failures are forced here, as no scene is known to reach them.
#include "closure/arc_graph.hpp"
#include "closure/arc_partition.hpp"

#include <catch2/catch.hpp>

using namespace cagecheck;
using namespace cagecheck::detail;

namespace {

// Shared points of two overlay components of slice a (0 and 1) with one of slice b (0): the
// first point of overlay component 0 is the one whose lookup is made to fail.
std::vector<SharedPoint> two_components() {
  return {SharedPoint{0, 0, KPoint(0, 0)}, SharedPoint{0, 0, KPoint(1, 0)},
          SharedPoint{1, 0, KPoint(5, 0)}};
}

// A slice's lookup that fails at x = 0 and puts x < 3 in component 7, the rest in 8.
std::optional<std::size_t> failing_at_origin(const KPoint& p) {
  if (p.x() == 0) return std::nullopt;
  return p.x() < 3 ? 7 : 8;
}

std::optional<std::size_t> all_in_component_2(const KPoint&) {
  return 2;
}

}  // namespace

TEST_CASE("a shared point the outer graph cannot locate is an internal error, not a lost link",
          "[arc_graph]") {
  CHECK_THROWS_AS(overlay_links(two_components(), failing_at_origin, all_in_component_2, true),
                  ProofInconsistency);
  CHECK_THROWS_AS(overlay_links(two_components(), all_in_component_2, failing_at_origin, true),
                  ProofInconsistency);
  CHECK_THROWS_WITH(overlay_links(two_components(), failing_at_origin, all_in_component_2, true),
                    Catch::Contains("internal error") && Catch::Contains("please report"));
}

TEST_CASE("the inner graph skips a point it cannot locate, and only that point", "[arc_graph]") {
  const std::vector<ArcLink> links =
      overlay_links(two_components(), failing_at_origin, all_in_component_2, false);
  // The failure at the origin is not remembered for overlay component 0: its next point links
  // component 7, and overlay component 1 links 8.
  REQUIRE(links.size() == 2);
  CHECK(links[0].from_component == 7);
  CHECK(links[0].to_component == 2);
  CHECK(links[0].point == KPoint(1, 0));
  CHECK(links[1].from_component == 8);
  CHECK(links[1].point == KPoint(5, 0));
}

TEST_CASE("located links are made once per pair of components", "[arc_graph]") {
  const std::vector<ArcLink> links =
      overlay_links(two_components(), all_in_component_2, all_in_component_2, true);
  REQUIRE(links.size() == 1);
  CHECK(links[0].point == KPoint(0, 0));
}

TEST_CASE(
    "a finer search that proves less than a cage, or an inner graph out of it, is an "
    "internal error",
    "[arc_graph]") {
  ArcSearch proof;
  proof.start_found = true;
  CHECK_NOTHROW(require_still_caged(proof));
  CHECK_NOTHROW(require_inside_cage(proof));
  ArcSearch escaping = proof;
  escaping.escaping_node = 3;
  CHECK_THROWS_AS(require_still_caged(escaping), ProofInconsistency);
  CHECK_THROWS_AS(require_inside_cage(escaping), ProofInconsistency);
  ArcSearch lost;
  CHECK_THROWS_AS(require_still_caged(lost), ProofInconsistency);
  // An inner graph without a start claims nothing: no contradiction.
  CHECK_NOTHROW(require_inside_cage(lost));
}

TEST_CASE("splitting a retired arc is refused before the partition changes", "[arc_graph]") {
  ArcPartition partition(Rational(1), 16);
  partition.cover_circle();
  const std::size_t first = partition.order().front();
  partition.split({first});
  const std::vector<std::size_t> before = partition.order();
  CHECK_THROWS_AS(partition.split({first}), std::logic_error);
  CHECK_THROWS_AS(partition.split({partition.order().back(), 100000}), std::logic_error);
  CHECK(partition.order() == before);
}
