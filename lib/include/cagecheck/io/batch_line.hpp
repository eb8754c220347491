// The lines of the runs over many scenes (docs/cli.md, `batch` and `crosscheck`), one scene each,
// made here so that `cagecheck batch`, `cagecheck crosscheck` and the Python package's cluster
// runs (docs/cluster.md) write the same characters for the same scene.
#pragma once

#include <cagecheck/closure/verify_options.hpp>
#include <cagecheck/decentral/crosscheck.hpp>
#include <cagecheck/scene/scene.hpp>

#include <cstdint>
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

/// `cagecheck batch`'s line: {"index", "scene" or "generator": {family, seed, index}} and verify's
/// JSON report (docs/cli.md), or "error" with the message that kept the scene from a verdict.
/// One line, no newline.
std::string batch_line_json(std::uint64_t index, const SceneOrigin& origin,
                            const VerifyOptions& options);

/// `cagecheck crosscheck --json`'s line for the scene (no disagreement kept): its name is the
/// file's path, or the generated scene's name.
std::string crosscheck_origin_line_json(std::uint64_t index, const SceneOrigin& origin,
                                        const CrosscheckOptions& options);

/// The scene files listed in `path`, one per line (blank lines and lines starting with # skipped;
/// relative paths are relative to the list's folder): `batch --list` and the cluster runs.
/// Throws std::runtime_error naming the file when it cannot be read.
std::vector<std::string> read_scene_list(const std::string& path);

/// The whole lines of a JSON-lines file (a last line without its newline, cut off when the run
/// writing it was killed, is not whole). Throws std::runtime_error naming the file.
std::string whole_lines(const std::string& path);

/// The scene numbers (field "index") of the whole lines of `path`, after cutting the file to
/// them; none when the file does not exist (`--resume`). Throws std::runtime_error naming the
/// file when it cannot be read or cut.
std::set<std::uint64_t> finished_scene_numbers(const std::string& path);

}  // namespace cagecheck
