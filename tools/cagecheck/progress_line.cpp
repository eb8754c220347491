#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace cagecheck::cli {

ProgressLine::ProgressLine(std::size_t total, std::string unit)
    : total_(total), unit_(std::move(unit)), shown_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

void ProgressLine::update(std::size_t done, const std::string& note) const {
  if (!shown_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  const double eta = rate > 0 && total_ >= done ? static_cast<double>(total_ - done) / rate : 0;
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * std::min(done, total_) / total_) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu  %.2f %s/s  ETA %dm%02ds %s ", filled, "==============================",
               width - filled, "", done, total_, rate, unit_.c_str(), static_cast<int>(eta) / 60, static_cast<int>(eta) % 60,
               note.c_str());
  std::fflush(stderr);
}

void ProgressLine::finish() const {
  if (shown_) std::fprintf(stderr, "\n");
}

}  // namespace cagecheck::cli
