// The lines of the runs over many scenes (docs/cli.md, `batch` and `crosscheck`), one scene each,
// made here so that `cagecheck batch`, `cagecheck crosscheck` and the Python package's cluster
// runs (docs/cluster.md) write the same characters for the same scene.
#pragma once

#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/decentral/crosscheck.hpp>
#include <cagecheck/scene/scene.hpp>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cagecheck {

/// Where scene number `index` of a run comes from: a scene file, or (path empty) the generator
/// family `family` with `seed`, as `cagecheck generate` numbers its scenes.
struct SceneOrigin {
  std::string path;
  std::string family;
  std::uint64_t seed = 0;
};

/// The scene, read (SceneError when malformed) or generated.
Scene load_origin(const SceneOrigin& origin, std::uint64_t index);

/// The options that shape a run's answers, as its lines record them (key "options", a JSON
/// object): every option of VerifyOptions but the stop flag and the ceiling, which runs over many
/// scenes do not set; for a cross-check also the decentralized test's.
std::string verify_options_json(const VerifyOptions& options);
std::string crosscheck_options_json(const CrosscheckOptions& options);

/// `cagecheck batch`'s line: {"index", "scene" or "generator": {family, seed, index}, "options"}
/// and verify's JSON report (docs/cli.md), or "error" with the message that kept the scene from a
/// verdict. One line, no newline.
std::string batch_line_json(std::uint64_t index, const SceneOrigin& origin,
                            const VerifyOptions& options);

/// `line` (a run's JSON line) with the keys that say which run it is of: "scene" or "generator"
/// (as in batch lines) and "options" (`options_json`).
std::string with_run_keys(const std::string& line, std::uint64_t index, const SceneOrigin& origin,
                          const std::string& options_json);

/// `cagecheck crosscheck --json`'s line for the scene (no disagreement kept): its name is the
/// file's path, or the generated scene's name; with_run_keys added.
std::string crosscheck_origin_line_json(std::uint64_t index, const SceneOrigin& origin,
                                        const CrosscheckOptions& options);

/// The scene files listed in `path`, one per line (blank lines and lines starting with # skipped;
/// relative paths are relative to the list's folder): `batch --list` and the cluster runs.
/// Throws std::runtime_error naming the file when it cannot be read.
std::vector<std::string> read_scene_list(const std::string& path);

/// The whole lines of a JSON-lines file (a last line without its newline, cut off when the run
/// writing it was killed, is not whole). Throws std::runtime_error naming the file.
std::string whole_lines(const std::string& path);

/// The scenes of a run by number (`cagecheck batch`'s numbering; a shard's scenes only).
using RunScenes = std::map<std::uint64_t, SceneOrigin>;

/// The scene numbers (field "index") of the whole lines of `path`, a file to resume; none when
/// it does not exist. Every whole line must be of this run, or nothing is kept: its index one of
/// `scenes`, its "scene" (or "generator": family, seed, index) that scene's origin, its "options"
/// `options_json`, and no scene twice; the first line that is not throws std::runtime_error
/// naming the file, the line and what differs. Then a last line that is not whole (cut off when
/// the run writing it was killed) is cut from the file. Throws std::runtime_error naming the file
/// when it cannot be read or cut.
std::set<std::uint64_t> resumable_scene_numbers(const std::string& path, const RunScenes& scenes,
                                                const std::string& options_json);

}  // namespace cagecheck
