#include <cagecheck/io/batch_line.hpp>

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/io/crosscheck_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/scene/generate.hpp>

#include <nlohmann/json.hpp>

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

}  // namespace cagecheck
