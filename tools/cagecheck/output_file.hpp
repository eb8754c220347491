// Output files and directories: checked before the work, written so that a failure never leaves
// a partial file behind, and failures reported as the user's error (a path that cannot be
// written), not as an internal one.
#pragma once

#include <stdexcept>
#include <string>

namespace cagecheck::cli {

/// An output path that cannot be written: its message names the path and the operating
/// system's reason. The CLI exits 2 (invalid input) on it.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws OutputError unless a file could be created at `path` (its directory exists and is
/// writable, and `path` is not a directory). Checked before the work, so that a bad path costs
/// nothing; the write can still fail later (a full disk), and says so then.
void check_output_file(const std::string& path);

/// Creates the directory (and its parents) if missing; OutputError when it cannot.
void make_output_directory(const std::string& path);

/// Prints a report to stdout when `output` is empty, else writes it there atomically; when that
/// write fails the report still goes to stdout (the work is not lost) and the OutputError
/// propagates (exit 2).
void write_or_print(const std::string& text, const std::string& output);

/// Writes `content` to `path` through a temporary file in the same directory and a rename.
/// Throws OutputError naming the path and the reason on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace cagecheck::cli
