// verify-trajectory's report (docs/simulation.md). The JSON keys are a contract.
#include <cagecheck/io/trajectory_report.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

json frame_json(std::size_t k, const FrameVerdict& v) {
  json line{
      {"frame", k}, {"verdict", verdict_name(v.verdict)}, {"seconds", v.seconds}, {"arcs", v.arcs}};
  if (!v.reason.empty()) line["reason"] = v.reason;
  if (!v.escape.empty()) line["escape"] = v.escape;
  return line;
}

void frame_lists_text(std::ostringstream& out, const Trajectory& t,
                      const std::vector<FrameVerdict>& verdicts, const TrajectoryCheck& c) {
  for (const auto* list : {&c.lost, &c.unproven}) {
    for (std::size_t k : *list) {
      const FrameVerdict& v = verdicts[k];
      out << (list == &c.lost ? "closure lost at frame " : "closure not proven at frame ") << k
          << " (step " << t.frames[k].step << ", phase " << phase_name(t.frames[k].phase)
          << "): " << verdict_name(v.verdict);
      if (!v.escape.empty()) out << ", " << v.escape;
      if (!v.reason.empty()) out << " (" << v.reason << ")";
      out << "\n";
    }
  }
}

}  // namespace

std::string frame_verdict_json(std::size_t frame, const FrameVerdict& verdict) {
  return frame_json(frame, verdict).dump();
}

FrameVerdict frame_verdict_from_json(const std::string& text) {
  const json line = json::parse(text);
  const std::optional<Verdict> verdict = verdict_from_name(line.at("verdict").get<std::string>());
  if (!verdict)
    throw std::runtime_error("frame verdict: unknown verdict " + line.at("verdict").dump());
  return FrameVerdict{*verdict, line.at("seconds").get<double>(),
                      line.at("arcs").get<std::size_t>(), line.value("reason", std::string()),
                      line.value("escape", std::string())};
}

std::string trajectory_check_json(const std::string& path, const Trajectory& t,
                                  const std::vector<FrameVerdict>& verdicts,
                                  const TrajectoryCheck& c) {
  json j{{"trajectory", path},
         {"frames", t.frames.size()},
         {"first_caged_frame", c.first_caged ? json(*c.first_caged) : json(nullptr)},
         {"lost_frames", c.lost},
         {"unproven_frames", c.unproven},
         {"claimed_not_proven_frames", c.claimed_not_proven},
         {"holds", c.exit_code() == 0}};
  json frames = json::array();
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    json f = frame_json(k, verdicts[k]);
    f["step"] = t.frames[k].step;
    f["time"] = t.frames[k].time;
    f["phase"] = phase_name(t.frames[k].phase);
    f["test_says"] = t.frames[k].test_says;
    frames.push_back(f);
  }
  j["per_frame"] = frames;
  return j.dump(2) + "\n";
}

std::string trajectory_check_text(const std::string& path, const Trajectory& t,
                                  const std::vector<FrameVerdict>& verdicts,
                                  const TrajectoryCheck& c) {
  std::ostringstream out;
  out << "trajectory       " << path << " (" << t.frames.size() << " frames, closure test "
      << closure_test_name(t.options.closure) << ")\n";
  out << "frame  step    time  phase      test says   exact verdict\n";
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const SimFrame& f = t.frames[k];
    char row[160];
    std::snprintf(row, sizeof row, "%5zu %5d %7.2f  %-9s  %-10s  %s", k, f.step, f.time,
                  phase_name(f.phase), f.test_says.c_str(), verdict_name(verdicts[k].verdict));
    out << row << "\n";
  }
  if (c.first_caged) {
    out << "closure first proven at frame " << *c.first_caged << " (step "
        << t.frames[*c.first_caged].step << ", phase " << phase_name(t.frames[*c.first_caged].phase)
        << ")\n";
  } else {
    out << "closure never proven\n";
  }
  if (c.holds()) out << "closure holds at every later frame\n";
  frame_lists_text(out, t, verdicts, c);
  if (!c.claimed_not_proven.empty()) {
    out << "the controller's test said closed but verify did not prove it at "
        << c.claimed_not_proven.size() << " frame(s), first " << c.claimed_not_proven.front()
        << "\n";
  }
  return out.str();
}

}  // namespace cagecheck
