// `cagecheck batch`: verify many scenes in worker processes, one JSON line per scene in the run's
// order, resumable and shardable (docs/cli.md, `batch`).
#include "batch.hpp"
#include "command.hpp"
#include "exit_codes.hpp"
#include "json_lines_file.hpp"
#include "output_file.hpp"
#include "scene_source.hpp"
#include "verify_option_set.hpp"

#include <cagecheck/io/batch_line.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace cagecheck::cli {
namespace {

using nlohmann::json;

struct BatchArgs {
  SceneSource source;
  std::string list;
  int jobs = 0;
  std::string shard;
  std::string resume;
  std::string output;
  std::string threshold;
  VerifyOptions options;
};

// What the run will do, checked before anything is written: the scenes, the shard, the output.
std::optional<std::string> usage_problem(BatchArgs& args, std::optional<Shard>& shard) {
  const int sources =
      !args.source.files.empty() + !args.list.empty() + !args.source.generate.empty();
  if (sources != 1) return "give scene files, --list FILE or --generate FAMILY (one of them)";
  if (std::string problem; !resolve_threshold(args.threshold, args.options, problem))
    return problem;
  if (!args.shard.empty()) {
    std::string problem;
    shard = parse_shard(args.shard, problem);
    if (!shard) return problem;
  }
  return std::nullopt;
}

// The run's positions: the scenes of the shard that the resumed file does not hold yet.
std::vector<std::size_t> scenes_to_run(const BatchArgs& args, const std::optional<Shard>& shard,
                                       const std::set<std::uint64_t>& finished) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < args.source.size(); ++k) {
    if (shard && k % shard->of != shard->index) continue;
    if (!finished.count(args.source.number(k))) out.push_back(k);
  }
  return out;
}

void print_summary(const std::map<std::string, std::size_t>& verdicts, std::size_t done,
                   const std::string& output) {
  std::cout << "batch: " << done << " scene" << (done == 1 ? "" : "s") << " verified";
  const char* separator = ": ";
  for (const auto& [verdict, n] : verdicts) {
    std::cout << separator << n << " " << verdict;
    separator = ", ";
  }
  std::cout << " -> " << output << "\n";
}

int run_batch_command(BatchArgs args) {
  std::optional<Shard> shard;
  if (const auto problem = usage_problem(args, shard)) {
    std::cerr << "cagecheck batch: " << *problem << "\n";
    return kExitUsage;
  }
  if (!args.list.empty()) {
    try {
      args.source.files = read_scene_list(args.list);
    } catch (const std::runtime_error& e) {
      std::cerr << "cagecheck batch: " << e.what() << "\n";
      return kExitInvalidInput;
    }
  }
  check_output_file(args.output);
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::set<std::uint64_t> finished;
  bool keep = false;
  if (!args.resume.empty()) {
    finished = finished_scenes(args.resume);
    const bool same = std::filesystem::exists(args.output) &&
                      std::filesystem::equivalent(args.resume, args.output);
    if (!same) copy_whole_lines(args.resume, args.output);
    keep = true;
  }
  const std::vector<std::size_t> todo = scenes_to_run(args, shard, finished);
  JsonLinesFile out(args.output, keep);
  std::map<std::string, std::size_t> verdicts;
  const std::size_t done = run_batch(
      todo.size(), args.jobs,
      [&](std::size_t p) {
        const std::size_t k = todo[p];
        return batch_line_json(args.source.number(k), args.source.origin(k), args.options);
      },
      [&](std::size_t p, const std::string& line) {
        const json j = json::parse(line, nullptr, false);
        ++verdicts[j.contains("verdict") ? j["verdict"].get<std::string>() : "errors"];
        out.put(p, line);
      });
  print_summary(verdicts, done, args.output);
  if (done < todo.size() || out.written() < todo.size()) {
    std::cerr << "interrupted: " << out.written() << " of " << todo.size()
              << " scenes written; --resume " << args.output << " goes on from there\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Verify many scenes: one JSON line per scene, in order, resumable, shardable");
  add_scene_source_options(cmd, args->source);
  cmd->add_option("--list", args->list,
                  "A file naming the scene files, one per line (relative to its folder)");
  cmd->add_option("--jobs", args->jobs, "Worker processes (default: all cores)");
  cmd->add_option("--shard", args->shard,
                  "I/N: only every N-th scene from the I-th (0 <= I < N), for job arrays");
  cmd->add_option("--resume", args->resume,
                  "Keep the lines of this file and verify only the scenes it lacks");
  cmd->add_option("-o,--output", args->output, "The JSON-lines file to write")->required();
  add_verify_options(cmd, args->options, args->threshold);
  return {cmd, [args] { return run_batch_command(*args); }};
}

}  // namespace cagecheck::cli
