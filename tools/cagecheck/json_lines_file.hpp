// A JSON-lines output file that a run over many scenes appends to in the run's order, and that a
// later run resumes: each line is written whole by one write as soon as every earlier line is,
// so a killed run loses only the scenes in flight, and a line cut off by a crash is dropped when
// the file is resumed.
#pragma once

#include <cagecheck/io/batch_line.hpp>

#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace cagecheck::cli {

/// The scene numbers (field "index") of the whole lines of `path`, a file to resume, after
/// checking that each is of this run (resumable_scene_numbers: `scenes`, `options_json`) and
/// cutting off a last line that is not whole; none when the file does not exist. Throws
/// OutputError when a line is of another run, or the file cannot be read or cut.
std::set<std::uint64_t> resumable_scenes(const std::string& path, const RunScenes& scenes,
                                         const std::string& options_json);

/// The whole lines of a run's file counted by verdict ("errors" for a line without one), and
/// how many lines it holds.
struct LineTally {
  std::map<std::string, std::size_t> verdicts;
  std::size_t lines = 0;
};
LineTally tally_lines(const std::string& path);

/// Copies the whole lines of `from` to `to` (replacing it): a resumed run writing elsewhere.
void copy_whole_lines(const std::string& from, const std::string& to);

class JsonLinesFile {
 public:
  /// Opens `path` for appending (created if missing; emptied first unless `keep`). Throws
  /// OutputError naming the path when it cannot.
  JsonLinesFile(const std::string& path, bool keep);
  ~JsonLinesFile();
  JsonLinesFile(const JsonLinesFile&) = delete;
  JsonLinesFile& operator=(const JsonLinesFile&) = delete;

  /// The line at position `position` of the run (0, 1, 2, ...; no newline inside): written once
  /// every earlier position's line is.
  void put(std::size_t position, const std::string& line);
  /// Lines written so far.
  std::size_t written() const { return next_; }

 private:
  void write_line(const std::string& line);
  std::string path_;
  int fd_ = -1;
  std::size_t next_ = 0;
  std::map<std::size_t, std::string> waiting_;
};

}  // namespace cagecheck::cli
