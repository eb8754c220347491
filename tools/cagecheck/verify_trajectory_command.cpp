// `cagecheck verify-trajectory`: verify at every frame of a trajectory, in worker processes;
// where closure is first proven and where it is lost (docs/simulation.md).
#include "batch.hpp"
#include "command.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"

#include <cagecheck/io/trajectory_file.hpp>
#include <cagecheck/io/trajectory_report.hpp>
#include <cagecheck/render/trajectory_page.hpp>

#include <unistd.h>

#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct VerifyTrajectoryArgs {
  std::string trajectory;
  int jobs = 0;
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
  bool continuous = false;
  bool json = false;
  std::string report;
  std::string output;
};

int run_verify_trajectory(VerifyTrajectoryArgs args) {
  check_output_files({args.report, args.output}, {args.trajectory});
  warn_unless_extension(args.report, ".html", "HTML");
  const Trajectory t = load_trajectory_file(args.trajectory);
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::vector<FrameVerdict> verdicts(t.frames.size());
  auto work = [&](std::size_t k) {
    FrameVerdict v = frame_verdict(t.frames[k], verify(t.frames[k].scene, args.verify));
    if (args.continuous && k + 1 < t.frames.size())
      v.interval = check_interval(t, k, v.verdict, args.verify);
    return frame_verdict_json(k, v);
  };
  const std::size_t done = run_batch(
      t.frames.size(), args.jobs, work,
      [&](std::size_t k, const std::string& line) { verdicts[k] = frame_verdict_from_json(line); },
      "frames");
  if (done < t.frames.size()) {
    std::cerr << "cagecheck verify-trajectory: interrupted after " << done << " of "
              << t.frames.size() << " frames; nothing written\n";
    return kExitInterrupted;
  }
  const TrajectoryCheck check = check_trajectory(t, verdicts);
  if (!args.report.empty()) {
    write_file_atomically(args.report, trajectory_report_html(args.trajectory, t, verdicts, check));
  }
  write_or_print(args.json ? trajectory_check_json(args.trajectory, t, verdicts, check)
                           : trajectory_check_text(args.trajectory, t, verdicts, check),
                 args.output);
  return check.exit_code();
}

}  // namespace

Command add_verify_trajectory_command(CLI::App& app) {
  auto args = std::make_shared<VerifyTrajectoryArgs>();
  CLI::App* cmd = app.add_subcommand("verify-trajectory",
                                     "Verify closure at every frame of a trajectory; report where "
                                     "it is lost (docs/simulation.md)");
  cmd->add_option("trajectory", args->trajectory, "Trajectory file written by simulate")
      ->required();
  cmd->add_option("--jobs", args->jobs, "Worker processes (default: all cores)");
  cmd->add_option("--time-limit", args->verify.time_limit,
                  "verify's time limit per frame (seconds)")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option("--max-arcs", args->verify.max_arcs, "verify's arc limit per frame")
      ->capture_default_str()
      ->check(in_range(4, 1 << 22));
  cmd->add_flag("--continuous", args->continuous,
                "Also prove each interval between frames: frame k with every radius reduced by the "
                "robots' drift until frame k + 1");
  cmd->add_option("--report", args->report,
                  "Also write one self-contained HTML page: the frames and intervals as a strip "
                  "over time");
  cmd->add_flag("--json", args->json, "Print the result as JSON");
  cmd->add_option("-o,--output", args->output, "Write the result to this file instead of stdout");
  return {cmd, [args] { return run_verify_trajectory(*args); }};
}

}  // namespace cagecheck::cli
