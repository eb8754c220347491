// crosscheck's lines, tally and kept disagreements (docs/crosscheck.md). The JSON keys are a
// contract (docs/cli.md).
#include <cagecheck/io/crosscheck_report.hpp>

#include <cagecheck/render/render_svg.hpp>
#include <cagecheck/scene/generate.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <utility>

namespace cagecheck {
namespace {

using nlohmann::json;

json matrix_json(const ConfusionMatrix& m) {
  return {{"decentral_closed",
           {{"caged", m.count[0][0]}, {"escapes", m.count[0][1]}, {"undecided", m.count[0][2]}}},
          {"decentral_open",
           {{"caged", m.count[1][0]}, {"escapes", m.count[1][1]}, {"undecided", m.count[1][2]}}}};
}

}  // namespace

std::string crosscheck_line_json(std::size_t index, const std::string& name,
                                 const CrosscheckRecord& r, const KeptDisagreement* kept,
                                 const KeptFiles& files) {
  json line{{"index", index}};
  line["name"] = name;
  line["decentral"] = r.decentral_closed ? "closed" : "open";
  line["preconditions_met"] = r.decentral_preconditions_met;
  line["exact"] = verdict_name(r.exact.verdict);
  line["seconds"] = r.exact.seconds;
  line["decentral_seconds"] = r.decentral_seconds;
  line["arcs"] = r.exact.arcs;
  line["symmetry"] = r.exact.symmetry;  // arcs cover 2 pi / symmetry (verify's JSON)
  if (r.exact.verdict == Verdict::Undecided) line["reason"] = r.exact.reason;
  const std::string kind = disagreement_kind(r);
  line["disagreement"] = kind.empty() ? json(nullptr) : json(kind);
  if (kept) {
    line["saved_robots"] = kept->scene.robots.size();
    line["saved_vertices"] = kept->scene.object.outer.size();
  }
  if (!files.scene.empty()) line["saved"] = files.scene;
  if (!files.picture.empty()) line["rendered"] = files.picture;
  return line.dump();
}

std::string crosscheck_error_line_json(std::size_t index, const std::string& what) {
  return json{{"index", index}, {"error", what}}.dump();
}

std::string disagreement_scene_file(const KeptDisagreement& kept) {
  return "# " + kept.kind + ": " + kept.verdicts + " (cagecheck crosscheck)\n" +
         scene_to_yaml(kept.scene);
}

std::string disagreement_picture(const KeptDisagreement& kept) {
  PictureOptions picture;
  picture.caption = {kept.kind + ": " + kept.verdicts,
                     "shrunk to " + std::to_string(kept.scene.robots.size()) + " robots and " +
                         std::to_string(kept.scene.object.outer.size()) +
                         " object vertices; shown at the start pose"};
  if (kept.record.exact.witness) picture.witness = *kept.record.exact.witness;
  return render_svg(kept.scene, identity_rotation(), picture);
}

std::optional<std::string> CrosscheckTally::add_line(const std::string& text) {
  const json line = json::parse(text);
  if (line.contains("error")) {
    ++errors_;
    return line["error"].get<std::string>();
  }
  CrosscheckRecord r;
  r.decentral_closed = line["decentral"] == "closed";
  r.exact.verdict =
      verdict_from_name(line["exact"].get<std::string>()).value_or(Verdict::Undecided);
  const bool met = line.value("preconditions_met", true);
  (met ? inside_ : outside_).add(r);
  if (!line["disagreement"].is_null()) {
    disagreements_.emplace_back(line["index"].get<std::size_t>(),
                                line["disagreement"].get<std::string>() + ": " +
                                    line["name"].get<std::string>() +
                                    (met ? "" : " (outside the test's preconditions)"));
  }
  return std::nullopt;
}

std::string CrosscheckTally::summary_json(std::size_t scenes, std::size_t first,
                                          std::size_t finished) const {
  json summary = matrix_json(inside_);
  summary["scenes"] = scenes;
  summary["first"] = first;
  summary["finished"] = finished;
  summary["errors"] = errors_;
  json outside = matrix_json(outside_);
  outside["scenes"] = outside_.total();
  summary["outside_preconditions"] = outside;
  return json{{"summary", summary}}.dump() + "\n";
}

std::string CrosscheckTally::text() const {
  std::ostringstream out;
  out << "scenes meeting the decentralized test's preconditions: " << inside_.total() << "\n"
      << inside_.text();
  if (outside_.total() > 0) {
    out << "scenes outside its preconditions (fewer than three robots, robots not all around the "
           "object, a "
           "robot in a hole, or obstacles): "
        << outside_.total() << "\n"
        << outside_.text();
  }
  if (errors_) out << errors_ << " scene(s) could not be read\n";
  // Worker processes finish in any order; the listing follows the scenes' order so that the
  // same run prints the same text.
  std::vector<std::pair<std::size_t, std::string>> listed = disagreements_;
  std::sort(listed.begin(), listed.end());
  for (const auto& d : listed) out << "  " << d.second << "\n";
  return out.str();
}

}  // namespace cagecheck
