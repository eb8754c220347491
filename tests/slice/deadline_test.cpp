// Stopping a sweep at any point (issue 18, item 8): an arrangement build stopped by its deadline
// inside the sweep's initialisation, inside the sweep proper or in the labelling after it throws
// TimeLimitReached and frees all it made (the sanitizer run's leak check fails otherwise: a stop
// once leaked the sweep's records, 230 MB on 400,000 segments); a build whose deadline comes one
// look later completes with the result of a build without deadline.
#include "slice/deadline.hpp"
#include "slice/cover_arrangement.hpp"

#include <CGAL/convex_hull_2.h>
#include <catch2/catch.hpp>

#include <random>

using namespace cagecheck::detail;

namespace {

// Random convex pieces, every third one twice (identical edges overlap: the sweep makes records
// of its own for overlaps, which a stop must free too).
std::vector<BoundarySegment> crowded_pieces(int count) {
  std::mt19937_64 random(20261216);
  std::uniform_int_distribution<long> coordinate(-400, 400);
  std::vector<BoundarySegment> segments;
  for (int i = 0; i < count; ++i) {
    std::vector<KPoint> points;
    for (int j = 0; j < 6; ++j) {
      points.emplace_back(FT(coordinate(random)) / 97, FT(coordinate(random)) / 97);
    }
    ConvexPiece hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull), Kernel());
    append_piece_boundary(hull, segments);
    if (i % 3 == 0) append_piece_boundary(hull, segments);
  }
  return segments;
}

}  // namespace

TEST_CASE("an arrangement build stops at any look at its deadline and frees what it made",
          "[time-limit]") {
  const std::vector<BoundarySegment> segments = crowded_pieces(60);
  const std::size_t curves = segments.size();
  const CoverArrangement whole(segments);

  // How many looks a complete build takes.
  const unsigned long plenty = 1ul << 40;
  const Deadline counting = Deadline::after_checks(plenty);
  const CoverArrangement counted(segments, counting);
  const unsigned long looks = plenty - counting.checks_left();
  INFO("segments " << curves << ", looks " << looks);
  // One before the sweep, two per segment while it sorts their ends, one per event after that.
  REQUIRE(looks > 2 * curves + 100);
  CHECK(counted.component_count() == whole.component_count());

  const std::vector<unsigned long> stops = {1,
                                            2,
                                            curves / 2,
                                            2 * curves,
                                            2 * curves + 1,
                                            2 * curves + 10,
                                            (2 * curves + looks) / 2,
                                            looks - 1,
                                            looks};
  for (const unsigned long stop : stops) {
    INFO("stopped at look " << stop);
    const Deadline deadline = Deadline::after_checks(stop);
    CHECK_THROWS_AS(CoverArrangement(segments, deadline), TimeLimitReached);
  }
  const Deadline late = Deadline::after_checks(looks + 1);
  const CoverArrangement finished(segments, late);
  CHECK(finished.component_count() == whole.component_count());
  CHECK(finished.unbounded_component() == whole.unbounded_component());
}

TEST_CASE("the deadlines' clock is steady_clock's, read at most a few ticks behind it",
          "[limits]") {
  // The coarse clock must share steady_clock's epoch, or every deadline would pass at once or
  // never: its readings lie between two precise ones, less a tick (milliseconds).
  for (int k = 0; k < 100; ++k) {
    const auto before = std::chrono::steady_clock::now();
    const auto coarse = deadline_clock_now();
    const auto after = std::chrono::steady_clock::now();
    CHECK(coarse <= after);
    CHECK(coarse >= before - std::chrono::milliseconds(50));
  }
  // A deadline a second away has not passed; one already gone has.
  const auto now = std::chrono::steady_clock::now();
  CHECK_FALSE(Deadline(now, 1.0).passed());
  CHECK(Deadline(now - std::chrono::seconds(2), 1.0).passed());
}
