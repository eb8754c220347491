// The time limit of a verification, checked inside long steps too (issue 18: a run checked it
// only between slices and ended after 137 s on a 60 s limit). Internal.
#pragma once

#include <atomic>
#include <chrono>
#include <ctime>

namespace cagecheck::detail {

/// Thrown where a deadline has passed; the verifiers turn it into `undecided`.
struct TimeLimitReached {};

/// Seconds to free one arrangement cell, before a verifier has measured it.
inline constexpr double kFirstSecondsPerCell = 4e-7;

/// Now, as the deadline checks read it: the coarse monotonic clock where there is one (Linux's
/// CLOCK_MONOTONIC_COARSE, the clock steady_clock reads, as of the last timer tick: a few
/// milliseconds behind at most), which costs a fraction of a precise reading. The checks run
/// millions of times in a long verify (4% of a margin search's profile went to reading the
/// clock). So a deadline is noticed up to a tick late: milliseconds on limits of seconds.
inline std::chrono::steady_clock::time_point deadline_clock_now() {
#if defined(CLOCK_MONOTONIC_COARSE)
  timespec t{};
  if (clock_gettime(CLOCK_MONOTONIC_COARSE, &t) == 0)
    return std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec)));
#endif
  return std::chrono::steady_clock::now();
}

/// A point in time after which work stops, or none.
class Deadline {
 public:
  Deadline() = default;  ///< no deadline
  /// `stop`: a flag another thread may set to end the work as if the time were up (the Python
  /// bindings set it on Ctrl-C), or none.
  Deadline(std::chrono::steady_clock::time_point started, double seconds,
           const std::atomic<bool>* stop = nullptr)
      : at_(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(seconds))),
        set_(true),
        immediate_(!(seconds > 0)),
        stop_(stop) {}

  /// A deadline that passes at its `checks`-th look, whatever the clock says: tests stop long
  /// steps at a chosen point with it (inside a sweep's initialisation or its sweep proper).
  static Deadline after_checks(unsigned long checks) {
    Deadline d;
    d.set_ = true;
    d.counted_ = true;
    d.checks_left_ = checks;
    return d;
  }

  /// For after_checks deadlines: the looks left before it passes.
  unsigned long checks_left() const { return checks_left_; }

  /// Passed, or too close to leave time for the clean-up after a stop: the reserve, and as much
  /// per cell of an arrangement under construction (`pending_cells` of them) as freeing takes.
  bool passed(double pending_cells = 0) const {
    if (!set_) return false;
    // No time at all has passed at once: the coarse clock may read a tick before `started` (a
    // precise reading), and a verify that fits in a tick would otherwise finish.
    if (immediate_) return true;
    if (stop_ && stop_->load(std::memory_order_relaxed)) return true;
    if (counted_) return checks_left_ == 0 || --checks_left_ == 0;
    const double keep = reserve_ + pending_cells * seconds_per_cell_;
    return deadline_clock_now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(keep)) >
           at_;
  }
  /// Time to keep free before the deadline, and what freeing one arrangement cell costs.
  void set_reserve(double seconds, double seconds_per_cell) {
    reserve_ = seconds;
    seconds_per_cell_ = seconds_per_cell;
  }
  /// Throws TimeLimitReached once the deadline has passed.
  void check(double pending_cells = 0) const {
    if (passed(pending_cells)) throw TimeLimitReached{};
  }

 private:
  std::chrono::steady_clock::time_point at_{};
  bool set_ = false;
  bool immediate_ = false;  // a limit of no time: passed at every look
  double reserve_ = 0;
  // Until a verifier has measured its own rate (set_reserve), this guess, on the safe side of
  // what freeing took here (2e-7 to 4e-7 s a cell): a run stopped inside its first slice must
  // keep room too (a 10 s limit on 1,600 robots ended after 11.5 s without it).
  double seconds_per_cell_ = kFirstSecondsPerCell;
  const std::atomic<bool>* stop_ = nullptr;
  bool counted_ = false;
  mutable unsigned long checks_left_ = 0;  // after_checks: looks left before it passes
};

}  // namespace cagecheck::detail
