// `cagecheck crosscheck`: the decentralized test against verify over many scenes, in worker
// processes (docs/crosscheck.md). The policy (what a disagreement is, how it is kept, how scenes
// are counted) is the library's; this file reads options, runs the batch and writes files.
#include "batch.hpp"
#include "command.hpp"
#include "enum_options.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "output_file.hpp"
#include "scene_source.hpp"

#include <cagecheck/io/batch_line.hpp>
#include <cagecheck/io/crosscheck_report.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/witness_file.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace cagecheck::cli {
namespace {

struct CrosscheckArgs {
  SceneSource source;  // the same scenes `batch` takes
  int jobs = 0;
  std::string save_dir;
  std::string render_dir;
  bool json = false;
  bool shrink = true;
  CrosscheckOptions options;
};

// Writes what was asked of a kept disagreement; returns where.
KeptFiles write_kept(const KeptDisagreement& kept, const CrosscheckArgs& args) {
  KeptFiles files;
  if (!args.save_dir.empty()) {
    const std::filesystem::path dir(args.save_dir);
    files.scene = (dir / (kept.base_name + ".yaml")).string();
    write_file_atomically(files.scene, disagreement_scene_file(kept));
    if (kept.record.exact.witness) {
      write_file_atomically((dir / (kept.base_name + ".witness.json")).string(),
                            witness_json(*kept.record.exact.witness));
    }
  }
  if (!args.render_dir.empty()) {
    files.picture = (std::filesystem::path(args.render_dir) / (kept.base_name + ".svg")).string();
    write_file_atomically(files.picture, disagreement_picture(kept));
  }
  return files;
}

// One scene, in a worker process: its line of the report.
std::string check_one(std::size_t k, const CrosscheckArgs& args) {
  const std::size_t i = static_cast<std::size_t>(args.source.number(k));
  try {
    const Scene scene = args.source.load(k);
    const CrosscheckRecord r = crosscheck_scene(scene, args.options);
    const std::string name = args.source.generate.empty() ? args.source.files[k] : r.name;
    const bool keep = !args.save_dir.empty() || !args.render_dir.empty();
    const std::optional<KeptDisagreement> kept =
        keep ? keep_disagreement(i, scene, r, args.options, args.shrink) : std::nullopt;
    const KeptFiles files = kept ? write_kept(*kept, args) : KeptFiles{};
    return with_run_keys(crosscheck_line_json(i, name, r, kept ? &*kept : nullptr, files), i,
                         args.source.origin(k), crosscheck_options_json(args.options));
  } catch (const std::exception& e) {
    return with_run_keys(crosscheck_error_line_json(i, e.what()), i, args.source.origin(k),
                         crosscheck_options_json(args.options));
  }
}

int run_crosscheck(CrosscheckArgs args) {
  if (args.source.files.empty() == args.source.generate.empty()) {
    std::cerr << "cagecheck crosscheck: give scene files or --generate FAMILY, not both\n";
    return kExitUsage;
  }
  if (args.jobs <= 0) args.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  if (!args.save_dir.empty()) make_output_directory(args.save_dir);
  if (!args.render_dir.empty()) make_output_directory(args.render_dir);
  const std::size_t count = args.source.size();
  CrosscheckTally tally;
  const std::size_t done = run_batch(
      count, args.jobs, [&](std::size_t k) { return check_one(k, args); },
      [&](std::size_t, const std::string& line) {
        if (args.json) std::cout << line << "\n" << std::flush;
        const std::optional<std::string> error = tally.add_line(line);
        if (error && !args.json) std::cerr << "error: " << *error << "\n";
      });
  if (args.json) {
    std::cout << tally.summary_json(count, args.source.number(0), done);
  } else {
    std::cout << tally.text();
  }
  if (done < count) {
    std::cerr << "interrupted: " << done << " of " << count
              << " scenes finished; the counts above are of those\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

Command add_crosscheck_command(CLI::App& app) {
  auto args = std::make_shared<CrosscheckArgs>();
  CLI::App* cmd =
      app.add_subcommand("crosscheck", "The decentralized test against verify, over many scenes");
  add_scene_source_options(cmd, args->source);
  cmd->add_option("--jobs", args->jobs, "Worker processes (default: all cores)");
  cmd->add_option("--save-disagreements", args->save_dir,
                  "Write every disagreement here as a scene file");
  cmd->add_option("--render", args->render_dir, "Draw every disagreement here as an SVG picture");
  cmd->add_flag("--json", args->json, "JSON lines: one per scene, then a summary");
  cmd->add_flag("!--no-shrink", args->shrink, "Save disagreements as found, not shrunk");
  add_variant_option(cmd, args->options.decentral.variant,
                     "Decentralized variant: sampled or min-width");
  cmd->add_option("--dtheta", args->options.decentral.dtheta_degrees,
                  "Decentralized sample spacing (degrees)")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->options.verify.time_limit,
                  "verify's time limit per scene (seconds)")
      ->capture_default_str()
      ->check(above(0.0, 1e7));
  cmd->add_option(
         "--max-arcs", args->options.verify.max_arcs,
         "verify's arc limit per scene (a limit that does not depend on the machine's speed)")
      ->capture_default_str()
      ->check(in_range(4, 4194304));
  return {cmd, [args] { return run_crosscheck(*args); }};
}

}  // namespace cagecheck::cli
