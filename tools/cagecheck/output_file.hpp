// Output files and directories: checked before the work, written so that a failure never leaves
// a partial file behind, and failures reported as the user's error (a path that cannot be
// written), not as an internal one.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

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

/// check_output_file for each non-empty path of `outputs`, and OutputError for one that names an
/// input of `inputs` (a scene, a trajectory, a list) or another output: writing it would replace
/// that file (`verify s.yaml -o s.yaml` once did).
void check_output_files(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs);

/// Warns on stderr when the non-empty `path` does not end in `extension` (".svg"), as the
/// `kind` of file written there ("SVG") would be misread (`render -o x.png` wrote SVG into a
/// .png).
void warn_unless_extension(const std::string& path, const std::string& extension,
                           const std::string& kind);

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
