#include "json_lines_file.hpp"

#include "output_file.hpp"

#include <cagecheck/io/batch_line.hpp>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace cagecheck::cli {
namespace {

OutputError failure(const std::string& path, const std::string& what) {
  return OutputError(path + ": " + what + ": " + std::strerror(errno));
}

// The library's reading errors are the user's: an unreadable or uncuttable file (exit 2).
template <class F>
auto as_output_error(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

}  // namespace

std::set<std::uint64_t> resumable_scenes(const std::string& path, const RunScenes& scenes,
                                         const std::string& options_json) {
  return as_output_error([&] { return resumable_scene_numbers(path, scenes, options_json); });
}

LineTally tally_lines(const std::string& path) {
  LineTally out;
  if (!std::filesystem::exists(path)) return out;
  std::istringstream lines(as_output_error([&] { return whole_lines(path); }));
  std::string line;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    ++out.lines;
    const bool verdict = j.is_object() && j.contains("verdict") && j["verdict"].is_string();
    ++out.verdicts[verdict ? j["verdict"].get<std::string>() : "errors"];
  }
  return out;
}

void copy_whole_lines(const std::string& from, const std::string& to) {
  write_file_atomically(to, std::filesystem::exists(from)
                                ? as_output_error([&] { return whole_lines(from); })
                                : std::string());
}

JsonLinesFile::JsonLinesFile(const std::string& path, bool keep) : path_(path) {
  fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | (keep ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) throw failure(path, "cannot open for writing");
}

JsonLinesFile::~JsonLinesFile() {
  if (fd_ >= 0) close(fd_);
}

void JsonLinesFile::put(std::size_t position, const std::string& line) {
  waiting_.emplace(position, line);
  for (auto it = waiting_.find(next_); it != waiting_.end(); it = waiting_.find(next_)) {
    write_line(it->second);
    waiting_.erase(it);
    ++next_;
  }
}

void JsonLinesFile::write_line(const std::string& line) {
  const std::string whole = line + "\n";
  std::size_t off = 0;
  while (off < whole.size()) {
    const ssize_t n = write(fd_, whole.data() + off, whole.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw failure(path_, "cannot write");
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace cagecheck::cli
