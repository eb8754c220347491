// A progress line with rate and ETA on stderr, shown only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <string>
#include <utility>

namespace cagecheck::cli {

/// Rate and time left from the progress of the last `window` seconds, not from the start: a
/// run whose steps get slower (a simulation's exact closure tests once robots surround the
/// object) would otherwise promise seconds and then minutes.
class RateWindow {
 public:
  explicit RateWindow(double window_seconds = 20) : window_(window_seconds) {}
  /// `done` units finished `seconds` after the start.
  void add(double seconds, std::size_t done);
  /// Units per second over the window (0 before two readings).
  double rate() const;
  /// Seconds until `total` at that rate (0 when no rate is known yet).
  double seconds_left(std::size_t total) const;

 private:
  double window_;
  std::deque<std::pair<double, std::size_t>> readings_;
};

class ProgressLine {
 public:
  /// `unit`: what is counted, plural ("scenes", "steps", "frames"). `may_end_early`: the run can
  /// stop before `total` (a simulation ends when the object arrives), so the time left is only
  /// an upper end ("at most").
  ProgressLine(std::size_t total, std::string unit, bool may_end_early = false);
  /// `note`: a short text after the counts (the simulation's phase), or empty.
  void update(std::size_t done, const std::string& note = "");
  void finish() const;

 private:
  std::size_t total_;
  std::string unit_;
  bool may_end_early_;
  bool shown_;
  std::chrono::steady_clock::time_point start_;
  RateWindow window_;
};

}  // namespace cagecheck::cli
