// A progress line with rate and ETA on stderr, shown only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace cagecheck::cli {

class ProgressLine {
 public:
  /// `unit`: what is counted, plural ("scenes", "steps").
  ProgressLine(std::size_t total, std::string unit);
  /// `note`: a short text after the counts (the simulation's phase), or empty.
  void update(std::size_t done, const std::string& note = "") const;
  void finish() const;

 private:
  std::size_t total_;
  std::string unit_;
  bool shown_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cagecheck::cli
