#include <cagecheck/io/nearest_name.hpp>

#include <algorithm>

namespace cagecheck {
namespace {

// Levenshtein distance, one row at a time.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates,
                                        std::size_t below) {
  std::optional<std::string> best;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < below) {
      below = d;
      best = c;
    }
  }
  return best;
}

}  // namespace cagecheck
