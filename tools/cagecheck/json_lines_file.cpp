#include "json_lines_file.hpp"

#include "output_file.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cagecheck::cli {
namespace {

OutputError failure(const std::string& path, const std::string& what) {
  return OutputError(path + ": " + what + ": " + std::strerror(errno));
}

// The file's whole lines (a last one without its newline is not whole).
std::string whole_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw failure(path, "cannot read the file to resume");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::size_t end = text.rfind('\n');
  text.resize(end == std::string::npos ? 0 : end + 1);
  return text;
}

}  // namespace

std::set<std::uint64_t> finished_scenes(const std::string& path) {
  std::set<std::uint64_t> out;
  if (!std::filesystem::exists(path)) return out;
  const std::string text = whole_lines(path);
  if (std::filesystem::file_size(path) != text.size()) {
    // A line cut off when the run that wrote it was killed: dropped, its scene runs again.
    if (truncate(path.c_str(), static_cast<off_t>(text.size())) != 0)
      throw failure(path, "cannot cut off the unfinished last line");
  }
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.contains("index") && j["index"].is_number_unsigned())
      out.insert(j["index"].get<std::uint64_t>());
  }
  return out;
}

void copy_whole_lines(const std::string& from, const std::string& to) {
  write_file_atomically(to, std::filesystem::exists(from) ? whole_lines(from) : std::string());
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
