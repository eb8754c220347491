// Witness files (docs/cli.md): exact numbers as strings, so a witness read back is the witness
// written. The JSON keys are a contract.
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/witness_file.hpp>

#include "io/file_kind.hpp"
#include "io/json_syntax.hpp"
#include "io/text_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

Rational exact(const json& j, const std::string& what) {
  if (!j.is_string())
    throw std::runtime_error("witness: " + what + " must be an exact number as a string");
  const ParsedNumber n = parse_exact_number(j.get<std::string>());
  if (!n.value) throw std::runtime_error("witness: " + what + ": " + n.problem);
  return *n.value;
}

}  // namespace

std::string witness_json(const EscapeWitness& w) {
  json poses = json::array();
  for (std::size_t i = 0; i < w.poses.size(); ++i) {
    const WitnessPose& p = w.poses[i];
    json pose{{"x", to_string(p.position.x)},
              {"y", to_string(p.position.y)},
              {"cos", to_string(p.rotation.cos)},
              {"sin", to_string(p.rotation.sin)},
              {"theta", p.theta}};
    if (i > 0 && std::isfinite(w.splits[i - 1])) pose["split"] = w.splits[i - 1];
    poses.push_back(pose);
  }
  return json{{"format", "cagecheck-witness/1"}, {"poses", poses}}.dump(1) + "\n";
}

EscapeWitness witness_from_json(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("witness: not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || doc.value("format", "") != "cagecheck-witness/1" ||
      !doc.contains("poses") || !doc["poses"].is_array()) {
    throw std::runtime_error(
        "witness: expected {\"format\": \"cagecheck-witness/1\", \"poses\": [...]}");
  }
  EscapeWitness w;
  for (std::size_t i = 0; i < doc["poses"].size(); ++i) {
    const json& p = doc["poses"][i];
    const std::string at = "poses[" + std::to_string(i) + "]";
    if (!p.is_object() || !p.contains("theta") || !p["theta"].is_number())
      throw std::runtime_error("witness: " + at + " needs x, y, cos, sin, theta");
    WitnessPose pose;
    pose.position =
        Point2{exact(p.value("x", json()), at + ".x"), exact(p.value("y", json()), at + ".y")};
    pose.rotation.cos = exact(p.value("cos", json()), at + ".cos");
    pose.rotation.sin = exact(p.value("sin", json()), at + ".sin");
    pose.theta = p["theta"].get<double>();
    if (i > 0)
      w.splits.push_back(p.contains("split") && p["split"].is_number() ? p["split"].get<double>()
                                                                       : std::nan(""));
    w.poses.push_back(pose);
  }
  return w;
}

EscapeWitness load_witness_file(const std::string& path) {
  return parse_witness(detail::read_text_file(path, "witness"), path);
}

EscapeWitness parse_witness(const std::string& text, const std::string& path) {
  // Another cagecheck file (validate SCENE SCENE), or JSON that does not parse: say what it is,
  // or where the syntax fails, not the JSON parser's own words.
  if (const auto kind = detail::file_kind(text); kind && *kind != detail::FileKind::Witness)
    throw SceneError(path, 0, 0, "", detail::wrong_file_message(*kind, detail::FileKind::Witness));
  if (const auto p = detail::json_syntax_problem(text))
    throw SceneError(path, p->line, p->column, "", "not valid JSON: " + p->message);
  try {
    return witness_from_json(text);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, 0, 0, "", e.what());
  }
}

}  // namespace cagecheck
