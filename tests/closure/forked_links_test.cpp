// One verify on several processes (VerifyOptions::jobs; forked_links.hpp, docs/theory.md "Links
// on several processes"): the batch a copy sends back reads back exactly (or not at all when cut
// short), a summary made elsewhere that differs from the one kept is refused, and verify's report
// and witness are the same, byte for byte but for the time taken, on one process and on several.
#include "closure/forked_links.hpp"

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/io/witness_file.hpp>
#include <cagecheck/scene/generate.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cerrno>

#include "support/data_scene.hpp"

using namespace cagecheck;
using namespace cagecheck::detail;
using cagecheck::test::data_scene;

namespace {

// The report as JSON without the seconds it took, and the witness's file text: what must not
// depend on the number of processes.
std::string without_time(const VerifyReport& r) {
  nlohmann::json j = nlohmann::json::parse(verify_report_json(r));
  j.erase("seconds");
  return j.dump() + (r.witness ? witness_json(*r.witness) : std::string());
}

void same_on_one_and_two(const Scene& scene, double bounds_tolerance, int max_arcs = 16384,
                         bool sampled_escapes = true) {
  VerifyOptions one;
  one.time_limit = 600;
  one.bounds_tolerance = bounds_tolerance;
  one.max_arcs = max_arcs;
  one.sampled_escapes = sampled_escapes;
  VerifyOptions two = one;
  two.jobs = 2;
  VerifyOptions three = one;
  three.jobs = 3;
  const VerifyReport a = verify(scene, one);
  CHECK(a.reason.find("time limit") == std::string::npos);
  CHECK(without_time(verify(scene, two)) == without_time(a));
  CHECK(without_time(verify(scene, three)) == without_time(a));
}

}  // namespace

TEST_CASE("a batch of links reads back exactly, and not at all when cut short", "[forked]") {
  LinkBatch batch;
  batch.model = ArcModel::InnerWindow;
  SliceSummary s;
  // A number no double holds, one large, zero.
  const Rational third(1, 3), large(mpz_class("123456789012345678901234567891"), mpz_class(7));
  s.components = {ComponentSummary{false, FT(0), to_ft(third)},
                  ComponentSummary{true, FT(0), FT(0)},
                  ComponentSummary{false, FT(0), to_ft(large)}};
  s.escaping = {0, 1, 1};
  batch.summaries.emplace_back(7, s);
  batch.summaries.emplace_back(0, SliceSummary{});
  batch.links.emplace_back(
      0, 7,
      std::vector<ArcLink>{ArcLink{0, 2, KPoint(to_ft(-third), to_ft(large))},
                           ArcLink{1, 0, KPoint(to_ft(Rational(-5, 1024)), FT(0))}});
  batch.links.emplace_back(7, 9, std::vector<ArcLink>{});
  const std::string text = link_batch_text(batch);
  const std::optional<LinkBatch> back = parse_link_batch(text);
  REQUIRE(back);
  CHECK(back->model == ArcModel::InnerWindow);
  REQUIRE(back->summaries.size() == 2);
  CHECK(back->summaries[0].first == 7);
  const SliceSummary& t = back->summaries[0].second;
  REQUIRE(t.components.size() == 3);
  CHECK(to_rational(t.components[0].farthest_squared) == third);
  CHECK(t.components[1].unbounded);
  CHECK_FALSE(t.components[2].unbounded);
  CHECK(to_rational(t.components[2].farthest_squared) == large);
  CHECK(t.escaping == std::vector<char>{0, 1, 1});
  CHECK(back->summaries[1].second.components.empty());
  REQUIRE(back->links.size() == 2);
  const auto& [a, b, links] = back->links[0];
  CHECK(a == 0);
  CHECK(b == 7);
  REQUIRE(links.size() == 2);
  CHECK(links[0].from_component == 0);
  CHECK(links[0].to_component == 2);
  CHECK(to_rational(links[0].point.x()) == -third);
  CHECK(to_rational(links[0].point.y()) == large);
  CHECK(to_rational(links[1].point.x()) == Rational(-5, 1024));
  CHECK(std::get<2>(back->links[1]).empty());
  // A copy that died mid-way: every shorter text is refused, none is read in part.
  for (std::size_t cut = 0; cut + 1 < text.size(); cut += 7)
    CHECK_FALSE(parse_link_batch(text.substr(0, cut)));
  CHECK_FALSE(parse_link_batch("M 9\nE\n"));
  CHECK_FALSE(parse_link_batch("M 0\nS 1 1 0 zz 0\nE\n"));
}

TEST_CASE("a summary made elsewhere must be the one kept", "[forked]") {
  const Scene scene = hexagon_ring_scene(6, 0.9);
  const SliceBuilder builder(scene);
  ArcPartition partition(builder.rho(), 16);
  partition.cover_circle();
  Deadline deadline;
  ArcSlices slices(scene, builder, partition, to_kernel(scene.reference), std::nullopt, deadline,
                   32);
  const std::size_t arc = partition.order().front();
  CHECK_FALSE(slices.summarized(arc, ArcModel::Outer));
  const SliceSummary made = slices.summary(arc, ArcModel::Outer);
  CHECK(slices.summarized(arc, ArcModel::Outer));
  CHECK_NOTHROW(slices.adopt_summary(arc, ArcModel::Outer, made));
  SliceSummary other = made;
  other.escaping.back() = other.escaping.back() ? 0 : 1;
  CHECK_THROWS_AS(slices.adopt_summary(arc, ArcModel::Outer, other), std::logic_error);
  // Adopted where none was made: kept, and a later build is checked against it.
  const std::size_t next = partition.order()[1];
  slices.adopt_summary(next, ArcModel::Inner, other);
  CHECK(slices.summarized(next, ArcModel::Inner));
  CHECK_THROWS_AS(slices.slice(next, ArcModel::Inner), std::logic_error);
}

TEST_CASE("the links a search needs, made on two processes, are the ones made on one", "[forked]") {
  const Scene scene = hexagon_ring_scene(8, 0.99);
  const SliceBuilder builder(scene);
  const KPoint start = to_kernel(scene.reference);
  auto links_on = [&](int jobs) {
    ArcPartition partition(builder.rho(), 32);
    partition.cover_circle();
    Deadline deadline;
    ArcSlices slices(scene, builder, partition, start, std::nullopt, deadline, 32);
    ArcGraph graph(partition, slices, deadline, true, true);
    std::vector<std::string> out;
    for (ArcModel model : {ArcModel::Outer, ArcModel::Inner}) {
      const auto pairs = graph.unmade_links(model);
      // The circle of arcs (the last beside the first), and the start slice beside both.
      CHECK(pairs.size() == partition.size() + 2);
      make_links_forked(graph, slices, model, jobs, deadline);
      if (jobs > 1) CHECK(graph.unmade_links(model).empty());
      for (const auto& [a, b] : pairs) {
        LinkBatch one;
        one.model = model;
        one.summaries.emplace_back(a, slices.summary(a, model));
        one.summaries.emplace_back(b, slices.summary(b, model));
        one.links.emplace_back(a, b, graph.links(a, b, model));
        out.push_back(link_batch_text(one));
      }
    }
    return out;
  };
  CHECK(links_on(2) == links_on(1));
}

TEST_CASE("a deadline passing on several processes ends the call, and no copy outlives it",
          "[forked]") {
  const Scene scene = hexagon_ring_scene(8, 0.99);
  const SliceBuilder builder(scene);
  const KPoint start = to_kernel(scene.reference);
  for (unsigned long checks : {1ul, 40ul, 400ul}) {
    INFO("checks " << checks);
    ArcPartition partition(builder.rho(), 32);
    partition.cover_circle();
    Deadline deadline = Deadline::after_checks(checks);
    ArcSlices slices(scene, builder, partition, start, std::nullopt, deadline, 32);
    ArcGraph graph(partition, slices, deadline, true, true);
    CHECK_THROWS_AS(make_links_forked(graph, slices, ArcModel::Outer, 3, deadline),
                    TimeLimitReached);
    // Every copy was reaped (none is left running, none a zombie).
    errno = 0;
    CHECK(waitpid(-1, nullptr, WNOHANG) == -1);
    CHECK(errno == ECHILD);
  }
}

TEST_CASE("verify on several processes reports what it reports on one", "[forked][verify]") {
  // A cage whose bounds are tightened; an escape through the inner graph.
  same_on_one_and_two(hexagon_ring_scene(6, 0.98), 0.05);
  same_on_one_and_two(data_scene("regression/keyhole-plate.yaml"), 1.0);
}

TEST_CASE("verify on several processes reports what it reports on one, near critical",
          "[forked][verify][slow]") {
  same_on_one_and_two(hexagon_ring_scene(8, 0.999), 0.05);
  same_on_one_and_two(data_scene("paper/fig10-twenty-robots.yaml"), 0.05);
  same_on_one_and_two(data_scene("regression/contact-bar-must-rotate.yaml"), 1.0);
  same_on_one_and_two(data_scene("examples/sampling-misses-escape.yaml"), 1.0);
  // Undecided at the arc limit (the proof alone): the same reason and the same unresolved arcs;
  // the proof alone's escape at 512 arcs, and with the sampling planner, the same escape and
  // witness.
  same_on_one_and_two(data_scene("regression/peg-in-square-hole.yaml"), 1.0, 256, false);
  same_on_one_and_two(data_scene("regression/peg-in-square-hole.yaml"), 1.0, 1024, false);
  same_on_one_and_two(data_scene("regression/peg-in-square-hole.yaml"), 1.0, 1024);
}
