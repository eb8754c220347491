// verify-trajectory's report (docs/simulation.md). The JSON keys are a contract.
#include <cagecheck/io/trajectory_report.hpp>

#include "io/report_numbers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

using detail::exact_json;

json interval_json(const IntervalCheck& c) {
  return {{"verdict", interval_verdict_name(c.verdict)},
          {"drift", exact_json(c.drift)},
          {"drift_recorded", c.drift_recorded},
          {"shrunk_verdict", verdict_name(c.shrunk)},
          {"margin_lower", c.margin_lower ? exact_json(*c.margin_lower) : json(nullptr)},
          {"seconds", c.seconds}};
}

Rational exact_from(const json& j) {
  const ParsedNumber n = parse_exact_number(j.at("exact").get<std::string>());
  if (!n.value) throw std::runtime_error("frame verdict: not an exact number: " + j.dump());
  return *n.value;
}

IntervalCheck interval_from_json(const json& j) {
  IntervalCheck c;
  const auto verdict = interval_verdict_from_name(j.at("verdict").get<std::string>());
  const auto shrunk = verdict_from_name(j.at("shrunk_verdict").get<std::string>());
  if (!verdict || !shrunk) throw std::runtime_error("frame verdict: bad interval " + j.dump());
  c.verdict = *verdict;
  c.shrunk = *shrunk;
  c.drift = exact_from(j.at("drift"));
  c.drift_recorded = j.at("drift_recorded").get<bool>();
  if (!j.at("margin_lower").is_null()) c.margin_lower = exact_from(j.at("margin_lower"));
  c.seconds = j.at("seconds").get<double>();
  return c;
}

json frame_json(std::size_t k, const FrameVerdict& v) {
  json line{
      {"frame", k}, {"verdict", verdict_name(v.verdict)}, {"seconds", v.seconds}, {"arcs", v.arcs}};
  if (!v.reason.empty()) line["reason"] = v.reason;
  if (!v.escape.empty()) line["escape"] = v.escape;
  if (v.interval) line["interval"] = interval_json(*v.interval);
  return line;
}

// Four significant digits: the table's cells and the summary are read, not parsed.
std::string short_number(double v) {
  return detail::short_number(v, 4);
}

// The table's last column with --continuous: what holds until the next frame.
std::string interval_cell(const FrameVerdict& v) {
  if (!v.interval) return "";
  const IntervalCheck& c = *v.interval;
  std::string cell = std::string("  ") + interval_verdict_name(c.verdict);
  if (c.verdict != IntervalVerdict::Lost) cell += " (drift " + short_number(to_double(c.drift));
  if (c.margin_lower) cell += ", margin " + short_number(to_double(*c.margin_lower));
  if (c.verdict != IntervalVerdict::Lost) cell += ")";
  return cell;
}

void continuous_text(std::ostringstream& out, const TrajectoryCheck& c,
                     const std::vector<FrameVerdict>& verdicts) {
  if (!c.continuous) return;
  const auto percent = [](double part, double whole) {
    return whole > 0 ? short_number(100 * part / whole) + "%" : std::string("-");
  };
  out << "caged throughout " << short_number(c.time_proven) << " of " << short_number(c.time_total)
      << " time units between frames: " << percent(c.time_proven, c.time_total)
      << " of the trajectory, " << percent(c.time_proven, c.time_after_first)
      << " after closure was first proven\n";
  for (std::size_t k : c.intervals_not_proven) {
    const IntervalCheck& i = *verdicts[k].interval;
    out << "interval " << k << "-" << k + 1 << " " << interval_verdict_name(i.verdict);
    if (i.margin_lower)
      out << " (margin at least " << short_number(to_double(*i.margin_lower)) << " < drift "
          << short_number(to_double(i.drift)) << ")";
    else if (i.verdict == IntervalVerdict::NotProven)
      out << " (frame " << k << " itself not proven caged)";
    out << "\n";
  }
  bool assumed = false;
  for (const FrameVerdict& v : verdicts)
    assumed = assumed || (v.interval && !v.interval->drift_recorded);
  if (assumed)
    out << "the file records no drift between frames: robots assumed to move straight from "
           "frame to frame\n";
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
  FrameVerdict v{*verdict,
                 line.at("seconds").get<double>(),
                 line.at("arcs").get<std::size_t>(),
                 line.value("reason", std::string()),
                 line.value("escape", std::string()),
                 std::nullopt};
  if (line.contains("interval")) v.interval = interval_from_json(line.at("interval"));
  return v;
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
  if (c.continuous) {
    j["continuous"] = {{"time_proven", c.time_proven},
                       {"time_total", c.time_total},
                       {"time_after_first", c.time_after_first},
                       {"fraction_proven", c.time_total > 0 ? c.time_proven / c.time_total : 0.0},
                       {"intervals_not_proven", c.intervals_not_proven}};
  }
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
  out << "frame  step    time  phase      test says   exact verdict"
      << (c.continuous ? "  until the next frame" : "") << "\n";
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const SimFrame& f = t.frames[k];
    char row[160];
    std::snprintf(row, sizeof row, "%5zu %5d %7.2f  %-9s  %-10s  %s", k, f.step, f.time,
                  phase_name(f.phase), f.test_says.c_str(), verdict_name(verdicts[k].verdict));
    std::string line = row;
    if (c.continuous) {
      line.resize(std::max<std::size_t>(line.size(), 61), ' ');
      line += interval_cell(verdicts[k]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << "\n";
  }
  if (c.first_caged) {
    out << "closure first proven at frame " << *c.first_caged << " (step "
        << t.frames[*c.first_caged].step << ", phase " << phase_name(t.frames[*c.first_caged].phase)
        << ")\n";
  } else {
    out << "closure never proven\n";
  }
  if (c.holds())
    out << "closure holds at every later frame" << (c.continuous ? " and between them" : "")
        << "\n";
  frame_lists_text(out, t, verdicts, c);
  continuous_text(out, c, verdicts);
  if (!c.claimed_not_proven.empty()) {
    out << "the controller's test said closed but verify did not prove it at "
        << c.claimed_not_proven.size() << " frame(s), first " << c.claimed_not_proven.front()
        << "\n";
  }
  return out.str();
}

}  // namespace cagecheck
