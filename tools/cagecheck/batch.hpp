// Running many scenes on several worker processes, with a progress line and a clean stop on
// Ctrl-C. Processes, not threads: the library is built without CGAL thread support.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace cagecheck::cli {

/// Runs `work(i)` for every i in [0, count) on `jobs` worker processes (jobs <= 1: in this
/// process), each next item to the first worker that is free. Each result line (no newline inside)
/// reaches `on_result(i, line)` in this process as soon as it is done. Shows a progress line with
/// rate and ETA on stderr when it is a terminal. On Ctrl-C the workers stop and the results so far
/// are kept. Returns the number of items finished.
std::size_t run_batch(std::size_t count, int jobs,
                      const std::function<std::string(std::size_t)>& work,
                      const std::function<void(std::size_t, const std::string&)>& on_result);

}  // namespace cagecheck::cli
