#include "sim_commands.hpp"

#include "batch.hpp"
#include "output_file.hpp"
#include "progress_line.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/trajectory_file.hpp>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace cagecheck::cli {
namespace {

constexpr int kExitInvalidInput = 2;
constexpr int kExitUsage = 64;

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

bool caged(const std::string& verdict) { return verdict == "caged" || verdict == "immobilized"; }

}  // namespace

int run_simulate(SimulateArgs args) {
  if (!args.goal.empty()) {
    double x = 0, y = 0;
    char tail = 0;
    if (std::sscanf(args.goal.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2 || !std::isfinite(x) || !std::isfinite(y)) {
      std::cerr << "cagecheck simulate: --goal: expected X,Y (two numbers), found '" << args.goal << "'\n";
      return kExitUsage;
    }
    args.options.goal = Vec2{x, y};
  }
  args.options.closure = args.closure == "decentral" ? ClosureTest::Decentral : ClosureTest::Exact;
  args.options.decentral.variant = args.variant == "min-width" ? DecentralVariant::MinWidth : DecentralVariant::Sampled;
  if (args.scatter > 0) args.options.scatter = Scatter{args.scatter, args.scatter_radius, args.seed};
  check_output_file(args.output);
  const Scene scene = load_scene_file(args.scene);
  ProgressLine progress(static_cast<std::size_t>(args.options.steps), "steps");
  Trajectory t;
  try {
    t = simulate(scene, args.options, [&](int step) {
      if (step % 10 == 0) progress.update(static_cast<std::size_t>(step));
    });
  } catch (const std::invalid_argument& e) {
    progress.finish();
    std::cerr << "error: " << args.scene << ": cannot simulate: " << e.what() << "\n";
    return kExitInvalidInput;
  }
  progress.finish();
  write_file_atomically(args.output, trajectory_to_yaml(t));
  std::cout << "wrote " << t.frames.size() << " frames to " << args.output << " (P_d " << fixed(t.separation, 4)
            << ", L_sen " << fixed(t.sensor_range, 4) << ")\n";
  // One definition, the one the trajectory's frames record: the first frame whose test says
  // closed (caged or immobilized for the exact test). The controllers act on it only once the
  // approach has settled (the paper's step (a) runs to its end), which may be later: said apart.
  int first_closed = -1, first_acted = -1;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const std::string& says = t.frames[k].test_says;
    if (first_closed < 0 && (says == "closed" || caged(says))) first_closed = static_cast<int>(k);
    const SimPhase phase = t.frames[k].phase;
    if (first_acted < 0 && phase != SimPhase::Approach && phase != SimPhase::Search) first_acted = static_cast<int>(k);
  }
  if (first_closed >= 0) {
    std::cout << "the " << closure_test_name(t.options.closure) << " closure test first said closed at frame " << first_closed
              << " (step " << t.frames[static_cast<std::size_t>(first_closed)].step << ")";
    if (first_acted >= 0 && first_acted != first_closed) {
      std::cout << "; the controllers acted on it from frame " << first_acted << " (step "
                << t.frames[static_cast<std::size_t>(first_acted)].step << "), once the approach had settled";
    }
    std::cout << "\n";
  } else {
    std::cout << "the " << closure_test_name(t.options.closure) << " closure test never said closed\n";
  }
  std::cout << "last frame: step " << t.frames.back().step << ", phase " << phase_name(t.frames.back().phase) << "\n";
  return 0;
}

int run_verify_trajectory(VerifyTrajectoryArgs args) {
  if (!args.output.empty()) check_output_file(args.output);
  const Trajectory t = load_trajectory_file(args.trajectory);
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::vector<nlohmann::json> results(t.frames.size());
  auto work = [&](std::size_t k) -> std::string {
    const VerifyReport r = verify(t.frames[k].scene, args.verify);
    nlohmann::json line{{"frame", k}, {"verdict", verdict_name(r.verdict)}, {"seconds", r.seconds}, {"arcs", r.arcs}};
    if (!r.reason.empty()) line["reason"] = r.reason;
    if (r.witness) {
      // How the object gets out, in a few words: the farthest the reference point goes, turns.
      const Point2& start = t.frames[k].scene.reference;
      double farthest = 0, turn = 0;
      for (const WitnessPose& p : r.witness->poses) {
        farthest = std::max(farthest, std::hypot(to_double(p.position.x - start.x), to_double(p.position.y - start.y)));
        turn = std::max(turn, std::abs(p.theta));
      }
      line["escape"] = std::to_string(r.witness->poses.size() - 1) + " legs, turning up to " + fixed(turn * 180 / M_PI, 1) +
                       " deg, out to " + fixed(farthest, 3) + " from the start";
    }
    return line.dump();
  };
  const std::size_t done = run_batch(t.frames.size(), args.jobs, work,
                                     [&](std::size_t k, const std::string& line) { results[k] = nlohmann::json::parse(line); });
  if (done < t.frames.size()) {
    std::cerr << "cagecheck verify-trajectory: interrupted after " << done << " of " << t.frames.size() << " frames\n";
    return 130;
  }

  // After the first proven cage, a frame that escapes has lost closure (proven); one that is
  // undecided has not been shown to keep it (unproven).
  std::optional<std::size_t> first_caged;
  std::vector<std::size_t> lost, unproven, claimed_not_proven;
  for (std::size_t k = 0; k < t.frames.size(); ++k) {
    const std::string verdict = results[k]["verdict"].get<std::string>();
    const bool proven = caged(verdict);
    const SimPhase phase = t.frames[k].phase;
    const bool controller_closed = phase == SimPhase::Closed || phase == SimPhase::Transport || phase == SimPhase::Arrived;
    if (proven && !first_caged) first_caged = k;
    if (!proven && first_caged) (verdict == "escapes" || verdict == "invalid" ? lost : unproven).push_back(k);
    if (!proven && controller_closed) claimed_not_proven.push_back(k);
  }
  const int code = !lost.empty() ? 1 : (!first_caged || !unproven.empty() ? 3 : 0);

  std::ostringstream out;
  if (args.json) {
    nlohmann::json j{{"trajectory", args.trajectory},
                     {"frames", t.frames.size()},
                     {"first_caged_frame", first_caged ? nlohmann::json(*first_caged) : nlohmann::json(nullptr)},
                     {"lost_frames", lost},
                     {"unproven_frames", unproven},
                     {"claimed_not_proven_frames", claimed_not_proven},
                     {"holds", code == 0}};
    nlohmann::json frames = nlohmann::json::array();
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
      nlohmann::json f = results[k];
      f["step"] = t.frames[k].step;
      f["time"] = t.frames[k].time;
      f["phase"] = phase_name(t.frames[k].phase);
      f["test_says"] = t.frames[k].test_says;
      frames.push_back(f);
    }
    j["per_frame"] = frames;
    out << j.dump(2) << "\n";
  } else {
    out << "trajectory       " << args.trajectory << " (" << t.frames.size() << " frames, closure test "
        << closure_test_name(t.options.closure) << ")\n";
    out << "frame  step    time  phase      test says   exact verdict\n";
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
      const SimFrame& f = t.frames[k];
      char row[160];
      std::snprintf(row, sizeof row, "%5zu %5d %7.2f  %-9s  %-10s  %s", k, f.step, f.time, phase_name(f.phase),
                    f.test_says.c_str(), results[k]["verdict"].get<std::string>().c_str());
      out << row << "\n";
    }
    if (first_caged) {
      out << "closure first proven at frame " << *first_caged << " (step " << t.frames[*first_caged].step << ", phase "
          << phase_name(t.frames[*first_caged].phase) << ")\n";
    } else {
      out << "closure never proven\n";
    }
    if (first_caged && lost.empty() && unproven.empty()) out << "closure holds at every later frame\n";
    for (const auto* list : {&lost, &unproven}) {
      for (std::size_t k : *list) {
        const nlohmann::json& r = results[k];
        out << (list == &lost ? "closure lost at frame " : "closure not proven at frame ") << k << " (step "
            << t.frames[k].step << ", phase " << phase_name(t.frames[k].phase) << "): " << r["verdict"].get<std::string>();
        if (r.contains("escape")) out << ", " << r["escape"].get<std::string>();
        if (r.contains("reason")) out << " (" << r["reason"].get<std::string>() << ")";
        out << "\n";
      }
    }
    if (!claimed_not_proven.empty()) {
      out << "the controller's test said closed but verify did not prove it at " << claimed_not_proven.size()
          << " frame(s), first " << claimed_not_proven.front() << "\n";
    }
  }
  write_or_print(out.str(), args.output);
  return code;
}

}  // namespace cagecheck::cli
