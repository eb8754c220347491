#include <cagecheck/io/batch_line.hpp>

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/crosscheck_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/scene/generate.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cagecheck {

Scene load_origin(const SceneOrigin& origin, std::uint64_t index) {
  if (!origin.path.empty()) return load_scene_file(origin.path);
  return generate_scene(origin.family, origin.seed, index);
}

std::string batch_line_json(std::uint64_t index, const SceneOrigin& origin,
                            const VerifyOptions& options) {
  using nlohmann::json;
  json line = {{"index", index}};
  if (!origin.path.empty()) {
    line["scene"] = origin.path;
  } else {
    line["generator"] = {{"family", origin.family}, {"seed", origin.seed}, {"index", index}};
  }
  try {
    line.update(json::parse(verify_report_json(verify(load_origin(origin, index), options))));
  } catch (const std::exception& e) {
    line["error"] = e.what();
  }
  return line.dump();
}

std::string crosscheck_origin_line_json(std::uint64_t index, const SceneOrigin& origin,
                                        const CrosscheckOptions& options) {
  const auto i = static_cast<std::size_t>(index);
  try {
    const CrosscheckRecord r = crosscheck_scene(load_origin(origin, index), options);
    return crosscheck_line_json(i, origin.path.empty() ? r.name : origin.path, r, nullptr, {});
  } catch (const std::exception& e) {
    return crosscheck_error_line_json(i, e.what());
  }
}

std::vector<std::string> read_scene_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the scene list");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      line.pop_back();
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    const std::filesystem::path p(line.substr(start));
    out.push_back(p.is_absolute() || folder.empty() ? p.string() : (folder / p).string());
  }
  return out;
}

std::string whole_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot read the file to resume: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::size_t end = text.rfind('\n');
  text.resize(end == std::string::npos ? 0 : end + 1);
  return text;
}

std::set<std::uint64_t> finished_scene_numbers(const std::string& path) {
  std::set<std::uint64_t> out;
  if (!std::filesystem::exists(path)) return out;
  const std::string text = whole_lines(path);
  if (std::filesystem::file_size(path) != text.size()) {
    // A line cut off when the run that wrote it was killed: dropped, its scene runs again.
    if (truncate(path.c_str(), static_cast<off_t>(text.size())) != 0)
      throw std::runtime_error(
          path + ": cannot cut off the unfinished last line: " + std::strerror(errno));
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

}  // namespace cagecheck
