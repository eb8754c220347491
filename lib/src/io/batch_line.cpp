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

namespace {

using nlohmann::json;

json verify_options_object(const VerifyOptions& o) {
  json threshold = nullptr;  // the scene's own
  if (o.threshold)
    threshold = o.threshold->distance ? json(to_string(*o.threshold->distance)) : "inf";
  return {{"mode", o.mode == VerifyMode::Sampled ? "sampled" : "certified"},
          {"threshold", threshold},
          {"slices", o.slices},
          {"initial_arcs", o.initial_arcs},
          {"max_arcs", o.max_arcs},
          {"contact_turn_arcs", o.contact_turn_arcs},
          {"time_limit", o.time_limit},
          {"disc_vertices", o.disc_vertices},
          {"max_disc_vertices", o.max_disc_vertices},
          {"bounds_tolerance", o.bounds_tolerance},
          {"straight_slides", o.straight_slides},
          {"sampled_escapes", o.sampled_escapes},
          {"cage_window", o.cage_window},
          {"hull_links", o.hull_links},
          {"drop_settled_slices", o.drop_settled_slices},
          {"symmetry", o.symmetry}};
}

void add_origin(json& line, std::uint64_t index, const SceneOrigin& origin) {
  if (!origin.path.empty()) {
    line["scene"] = origin.path;
  } else {
    line["generator"] = {{"family", origin.family}, {"seed", origin.seed}, {"index", index}};
  }
}

// The origin a line names, in words: "file data/a.yaml", "generator ring, seed 1, index 4".
std::string origin_words(const json& line) {
  if (line.contains("scene") && line["scene"].is_string())
    return "the file " + line["scene"].get<std::string>();
  if (line.contains("generator") && line["generator"].is_object()) {
    const json& g = line["generator"];
    return "the generator " + g.value("family", std::string("?")) + ", seed " +
           std::to_string(g.value("seed", std::uint64_t{0})) + ", index " +
           std::to_string(g.value("index", std::uint64_t{0}));
  }
  return "no scene";
}

std::string origin_words(const SceneOrigin& origin, std::uint64_t index) {
  json line;
  add_origin(line, index, origin);
  return origin_words(line);
}

// Why the line is not of this run, empty when it is.
std::string resume_mismatch(const json& line, const RunScenes& scenes, const json& options,
                            const std::set<std::uint64_t>& seen) {
  if (!line.is_object() || !line.contains("index") || !line["index"].is_number_unsigned())
    return "not a line of a run (no scene index)";
  const std::uint64_t index = line["index"].get<std::uint64_t>();
  const auto it = scenes.find(index);
  if (it == scenes.end())
    return "scene " + std::to_string(index) + " (" + origin_words(line) +
           ") is not one of this run's scenes";
  if (seen.count(index)) return "scene " + std::to_string(index) + " twice";
  json expected;
  add_origin(expected, index, it->second);
  const bool same_scene =
      expected.contains("scene")
          ? line.contains("scene") && line["scene"] == expected["scene"]
          : line.contains("generator") && line["generator"] == expected["generator"];
  if (!same_scene)
    return "scene " + std::to_string(index) + " is " + origin_words(line) + ", in this run " +
           origin_words(it->second, index);
  if (!line.contains("options") || !line["options"].is_object())
    return "no options recorded (written by an earlier cagecheck?), so it cannot be told from "
           "another run's";
  for (const auto& [key, want] : options.items()) {
    const json& had = line["options"].contains(key) ? line["options"][key] : json(nullptr);
    if (had != want)
      return "verified with " + key + " " + had.dump() + ", this run uses " + want.dump();
  }
  return {};
}

}  // namespace

std::string verify_options_json(const VerifyOptions& options) {
  return verify_options_object(options).dump();
}

std::string crosscheck_options_json(const CrosscheckOptions& options) {
  json o = verify_options_object(options.verify);
  o["variant"] = options.decentral.variant == DecentralVariant::MinWidth ? "min-width" : "sampled";
  o["dtheta"] = options.decentral.dtheta_degrees;
  return o.dump();
}

std::string with_run_keys(const std::string& line, std::uint64_t index, const SceneOrigin& origin,
                          const std::string& options_json) {
  json j = json::parse(line);
  add_origin(j, index, origin);
  j["options"] = json::parse(options_json);
  return j.dump();
}

std::string batch_line_json(std::uint64_t index, const SceneOrigin& origin,
                            const VerifyOptions& options) {
  json line = {{"index", index}};
  add_origin(line, index, origin);
  line["options"] = verify_options_object(options);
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
    return with_run_keys(
        crosscheck_line_json(i, origin.path.empty() ? r.name : origin.path, r, nullptr, {}), index,
        origin, crosscheck_options_json(options));
  } catch (const std::exception& e) {
    return with_run_keys(crosscheck_error_line_json(i, e.what()), index, origin,
                         crosscheck_options_json(options));
  }
}

std::vector<std::string> read_scene_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the scene list: " + std::strerror(errno));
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

std::set<std::uint64_t> resumable_scene_numbers(const std::string& path, const RunScenes& scenes,
                                                const std::string& options_json) {
  std::set<std::uint64_t> out;
  if (!std::filesystem::exists(path)) return out;
  const std::string text = whole_lines(path);
  const json options = json::parse(options_json);
  std::istringstream lines(text);
  std::string line;
  for (std::size_t number = 1; std::getline(lines, line); ++number) {
    const json j = json::parse(line, nullptr, false);
    const std::string problem =
        j.is_discarded() ? "not a JSON line" : resume_mismatch(j, scenes, options, out);
    if (!problem.empty())
      throw std::runtime_error(path + ":" + std::to_string(number) +
                               ": cannot resume from this file: " + problem +
                               " (--resume takes the output of the same run: the same scenes "
                               "and options)");
    out.insert(j["index"].get<std::uint64_t>());
  }
  if (std::filesystem::file_size(path) != text.size()) {
    // A line cut off when the run that wrote it was killed: dropped, its scene runs again.
    if (truncate(path.c_str(), static_cast<off_t>(text.size())) != 0)
      throw std::runtime_error(
          path + ": cannot cut off the unfinished last line: " + std::strerror(errno));
  }
  return out;
}

}  // namespace cagecheck
