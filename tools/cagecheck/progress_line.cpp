#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cagecheck::cli {

void RateWindow::add(double seconds, std::size_t done) {
  readings_.emplace_back(seconds, done);
  // Keep one reading older than the window, so that the window is always spanned.
  while (readings_.size() > 2 && readings_[1].first < seconds - window_) readings_.pop_front();
}

double RateWindow::rate() const {
  if (readings_.size() < 2) return 0;
  const double dt = readings_.back().first - readings_.front().first;
  const double units =
      static_cast<double>(readings_.back().second) - static_cast<double>(readings_.front().second);
  return dt > 0 && units > 0 ? units / dt : 0;
}

double RateWindow::seconds_left(std::size_t total) const {
  const double r = rate();
  if (r <= 0 || readings_.empty() || total <= readings_.back().second) return 0;
  return static_cast<double>(total - readings_.back().second) / r;
}

ProgressLine::ProgressLine(std::size_t total, std::string unit, bool may_end_early)
    : total_(total),
      unit_(std::move(unit)),
      may_end_early_(may_end_early),
      shown_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::update(std::size_t done, const std::string& note) {
  if (!shown_) return;
  window_.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(),
              done);
  const double rate = window_.rate();
  const double eta = window_.seconds_left(total_);
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * std::min(done, total_) / total_) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu  %.2f %s/s  ETA %s%dm%02ds %s ", filled,
               "==============================", width - filled, "", done, total_, rate,
               unit_.c_str(), may_end_early_ ? "at most " : "", static_cast<int>(eta) / 60,
               static_cast<int>(eta) % 60, note.c_str());
  std::fflush(stderr);
}

void ProgressLine::finish() const {
  if (shown_) std::fprintf(stderr, "\n");
}

}  // namespace cagecheck::cli
