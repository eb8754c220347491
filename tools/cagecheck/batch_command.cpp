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

// The run's positions: the scenes of the shard.
std::vector<std::size_t> shard_positions(const BatchArgs& args, const std::optional<Shard>& shard) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < args.source.size(); ++k) {
    if (!shard || k % shard->of == shard->index) out.push_back(k);
  }
  return out;
}

// What the output file holds at the end, counted from the file itself: the lines kept from the
// resumed file and the new ones.
void print_summary(const std::string& output, std::size_t kept) {
  const LineTally t = tally_lines(output);
  std::cout << "batch: " << t.lines << " scene" << (t.lines == 1 ? "" : "s") << " in " << output
            << " (" << kept << " kept, " << t.lines - std::min(kept, t.lines) << " new)";
  const char* separator = ": ";
  for (const auto& [verdict, n] : t.verdicts) {
    std::cout << separator << n << " " << verdict;
    separator = ", ";
  }
  std::cout << "\n";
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
  std::vector<std::string> inputs = args.source.files;
  if (!args.list.empty()) inputs.push_back(args.list);
  check_output_files({args.output}, inputs);
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  const std::vector<std::size_t> positions = shard_positions(args, shard);
  std::set<std::uint64_t> kept;
  bool keep = false;
  if (!args.resume.empty()) {
    RunScenes scenes;
    for (std::size_t k : positions) scenes.emplace(args.source.number(k), args.source.origin(k));
    kept = resumable_scenes(args.resume, scenes, verify_options_json(args.options));
    const bool same = std::filesystem::exists(args.output) &&
                      std::filesystem::equivalent(args.resume, args.output);
    if (!same) copy_whole_lines(args.resume, args.output);
    keep = true;
  }
  std::vector<std::size_t> todo;
  for (std::size_t k : positions) {
    if (!kept.count(args.source.number(k))) todo.push_back(k);
  }
  JsonLinesFile out(args.output, keep);
  const std::size_t done = run_batch(
      todo.size(), args.jobs,
      [&](std::size_t p) {
        const std::size_t k = todo[p];
        return batch_line_json(args.source.number(k), args.source.origin(k), args.options);
      },
      [&](std::size_t p, const std::string& line) { out.put(p, line); });
  print_summary(args.output, kept.size());
  if (done < todo.size() || out.written() < todo.size()) {
    std::cerr << "interrupted: " << out.written() << " of " << todo.size()
              << " new scenes written; --resume " << args.output << " goes on from there\n";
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
