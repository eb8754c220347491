// Verify reports and witness files (docs/cli.md). The JSON keys are a contract.
#include <cagecheck/report.hpp>
#include <cagecheck/scene_io.hpp>

#include "text_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

std::string fixed(double v, int digits = 6) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

json witness_poses(const EscapeWitness& w) {
  json poses = json::array();
  for (const WitnessPose& p : w.poses) poses.push_back({to_double(p.position.x), to_double(p.position.y), p.theta});
  return poses;
}

Rational exact(const json& j, const std::string& what) {
  if (!j.is_string()) throw std::runtime_error("witness: " + what + " must be an exact number as a string");
  const ParsedNumber n = parse_exact_number(j.get<std::string>());
  if (!n.value) throw std::runtime_error("witness: " + what + ": " + n.problem);
  return *n.value;
}

}  // namespace

std::string verify_report_json(const VerifyReport& r) {
  json doc{{"verdict", verdict_name(r.verdict)},
           {"mode", r.mode == VerifyMode::Certified ? "certified" : "sampled"},
           {"certified", r.mode == VerifyMode::Certified},
           {"reference", {to_double(r.reference.x), to_double(r.reference.y)}},
           {"threshold", r.threshold ? json(to_double(*r.threshold)) : json(nullptr)},
           {"arcs", r.arcs},
           {"disc_vertices", r.disc_vertices},
           {"seconds", r.seconds}};
  if (!r.scene_name.empty()) doc["name"] = r.scene_name;
  if (!r.reason.empty()) doc["reason"] = r.reason;
  if (r.verdict == Verdict::Invalid) {
    json p = json::array();
    for (const Penetration& x : r.penetrations) p.push_back(x.element);
    doc["penetrates"] = p;
  }
  if (r.verdict == Verdict::Caged || r.verdict == Verdict::Immobilized || r.verdict == Verdict::ClosedAtSamples) {
    doc["orientations"] = {{"full_turn", r.full_turn}, {"min", r.orientation_min}, {"max", r.orientation_max}};
    doc["max_displacement"] = {{"lower", r.max_displacement_lower}, {"upper", r.max_displacement_upper}};
    if (r.cage_window > 0) doc["cage_window"] = r.cage_window;
  }
  if (r.verdict == Verdict::Escapes && r.witness) doc["witness"] = witness_poses(*r.witness);
  if (r.verdict == Verdict::Undecided) {
    doc["finest_arc"] = r.finest_arc;
    doc["finest_epsilon"] = r.finest_epsilon;
  }
  return doc.dump(2) + "\n";
}

std::string verify_report_text(const VerifyReport& r) {
  std::ostringstream s;
  if (!r.scene_name.empty()) s << "name             " << r.scene_name << "\n";
  s << "verdict          " << verdict_name(r.verdict);
  if (r.mode == VerifyMode::Sampled) s << " (sampled mode: a claim about the samples, not a proof)";
  s << "\n";
  if (!r.reason.empty()) s << "  reason         " << r.reason << "\n";
  s << "  reference      (" << fixed(to_double(r.reference.x), 10) << ", " << fixed(to_double(r.reference.y), 10) << ")\n";
  s << "  threshold      " << (r.threshold ? to_string(*r.threshold) : std::string("inf")) << "\n";
  if (r.verdict == Verdict::Caged || r.verdict == Verdict::Immobilized) {
    if (r.full_turn) {
      s << "  orientations   the object may turn a full circle\n";
    } else {
      s << "  orientations   within [" << fixed(r.orientation_min * 180 / M_PI) << ", "
        << fixed(r.orientation_max * 180 / M_PI) << "] deg of the file's pose\n";
    }
    s << "  displacement   the reference point can move at most " << fixed(r.max_displacement_upper)
      << " (and at least " << fixed(r.max_displacement_lower) << ")\n";
  }
  if (r.verdict == Verdict::ClosedAtSamples) {
    // What the samples saw, no bound on the motion: nothing is known between them.
    if (r.full_turn) {
      s << "  orientations   tracked through every sample\n";
    } else {
      s << "  orientations   tracked from " << fixed(r.orientation_min * 180 / M_PI) << " to "
        << fixed(r.orientation_max * 180 / M_PI) << " deg, then no overlap with the next sample\n";
    }
    s << "  displacement   at most " << fixed(r.max_displacement_upper) << " at the samples\n";
  }
  if (r.verdict == Verdict::Escapes && r.witness) {
    const WitnessPose& last = r.witness->poses.back();
    s << "  witness        " << r.witness->poses.size() << " poses, validated; ends at ("
      << fixed(to_double(last.position.x)) << ", " << fixed(to_double(last.position.y)) << ") turned "
      << fixed(last.theta * 180 / M_PI) << " deg\n";
  }
  if (r.verdict == Verdict::Undecided) {
    s << "  finest arc     " << fixed(r.finest_arc * 180 / M_PI) << " deg (epsilon " << fixed(r.finest_epsilon) << ")\n";
  }
  s << "  arcs           " << r.arcs << (r.mode == VerifyMode::Sampled ? " sample slices" : "") << ", disc polygons of "
    << r.disc_vertices << " corners\n";
  s << "  time           " << fixed(r.seconds, 3) << " s\n";
  return s.str();
}

std::string witness_json(const EscapeWitness& w) {
  json poses = json::array();
  for (std::size_t i = 0; i < w.poses.size(); ++i) {
    const WitnessPose& p = w.poses[i];
    json pose{{"x", to_string(p.position.x)}, {"y", to_string(p.position.y)},
              {"cos", to_string(p.rotation.cos)}, {"sin", to_string(p.rotation.sin)}, {"theta", p.theta}};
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
  if (!doc.is_object() || doc.value("format", "") != "cagecheck-witness/1" || !doc.contains("poses") ||
      !doc["poses"].is_array()) {
    throw std::runtime_error("witness: expected {\"format\": \"cagecheck-witness/1\", \"poses\": [...]}");
  }
  EscapeWitness w;
  for (std::size_t i = 0; i < doc["poses"].size(); ++i) {
    const json& p = doc["poses"][i];
    const std::string at = "poses[" + std::to_string(i) + "]";
    if (!p.is_object() || !p.contains("theta") || !p["theta"].is_number()) throw std::runtime_error("witness: " + at + " needs x, y, cos, sin, theta");
    WitnessPose pose;
    pose.position = Point2{exact(p.value("x", json()), at + ".x"), exact(p.value("y", json()), at + ".y")};
    pose.rotation.cos = exact(p.value("cos", json()), at + ".cos");
    pose.rotation.sin = exact(p.value("sin", json()), at + ".sin");
    pose.theta = p["theta"].get<double>();
    if (i > 0) w.splits.push_back(p.contains("split") && p["split"].is_number() ? p["split"].get<double>() : std::nan(""));
    w.poses.push_back(pose);
  }
  return w;
}

EscapeWitness load_witness_file(const std::string& path) {
  const std::string text = detail::read_text_file(path, "witness");
  try {
    return witness_from_json(text);
  } catch (const std::runtime_error& e) {
    throw SceneError(path, 0, 0, "", e.what());
  }
}

}  // namespace cagecheck
