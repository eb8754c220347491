// Running many scenes on several worker processes, with a progress line and a clean stop on
// Ctrl-C. Processes, not threads: the library is built without CGAL thread support.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace cagecheck::cli {

/// Runs `work(i)` for every i in [0, count) on `jobs` worker processes (at least one, never more
/// than the items), each next item to the first worker that is free. Each result line (no
/// newline inside) reaches `on_result(i, line)` in this process as soon as it is done. Shows a
/// progress line with rate and ETA on stderr when it is a terminal, counting `unit` ("scenes",
/// "frames"). On Ctrl-C the workers stop at once (the item each was on is lost) and the results
/// so far are kept. Returns the number of items finished.
std::size_t run_batch(std::size_t count, int jobs,
                      const std::function<std::string(std::size_t)>& work,
                      const std::function<void(std::size_t, const std::string&)>& on_result,
                      const std::string& unit = "scenes");

/// Whether Ctrl-C ended the last run_batch.
bool batch_interrupted();

}  // namespace cagecheck::cli
