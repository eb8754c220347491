// The progress line's rate and time left come from a moving window (issue 19, item 15: the
// simulation's ETA jumped from 0m04s to 5m35s when its steps got slower).
#include "tools/cagecheck/progress_line.hpp"

#include <catch2/catch.hpp>

using cagecheck::cli::RateWindow;

TEST_CASE("the time left follows the recent rate, not the average since the start", "[progress]") {
  RateWindow w(20);
  CHECK(w.rate() == 0);
  CHECK(w.seconds_left(100) == 0);
  // 50 units in the first 5 s (fast), then 1 unit per second.
  for (int t = 0; t <= 5; ++t) w.add(t, static_cast<std::size_t>(10 * t));
  CHECK(w.rate() == Approx(10));
  for (int t = 6; t <= 60; ++t) w.add(t, static_cast<std::size_t>(50 + (t - 5)));
  // Done: 105 of 1105. The average since the start (105 / 60 s) would promise 571 s; the
  // last 20 s say one unit per second: 1000 s.
  CHECK(w.rate() == Approx(1.0).epsilon(0.06));
  CHECK(w.seconds_left(1105) == Approx(1000).epsilon(0.06));
  CHECK(w.seconds_left(50) == 0);
}
