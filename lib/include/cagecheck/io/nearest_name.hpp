// "Did you mean ...?": the name closest to a misspelt one, for messages about unknown keys,
// commands and options.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// The candidate with the fewest single-character edits from `word`, if it takes fewer than
/// `below` edits (ties: the first one listed).
std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates,
                                        std::size_t below = 3);

}  // namespace cagecheck
