// The scenes of a run over many (`batch`, `crosscheck`): scene files, a list of them, or a
// generator family with a seed, each scene with its number in the whole run, and the every-N-th
// share of a shard.
#pragma once

#include <cagecheck/io/batch_line.hpp>
#include <cagecheck/scene/scene.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace cagecheck::cli {

struct SceneSource {
  std::vector<std::string> files;  ///< scene files, or empty with `generate`
  std::string generate;            ///< a generator family, or "all" (every family in turn)
  std::uint64_t seed = 1;
  std::uint64_t count = 100;
  std::uint64_t first = 0;  ///< the number of the first generated scene

  /// Scenes in the whole run.
  std::size_t size() const;
  /// The k-th scene's number: its index among the files, or `first + k` when generated (so that
  /// runs split into chunks number their scenes as the whole run would).
  std::uint64_t number(std::size_t k) const;
  /// The k-th scene, read or generated (a malformed file throws SceneError).
  Scene load(std::size_t k) const;
  /// Where the k-th scene comes from (the file, or the family it is generated from).
  SceneOrigin origin(std::size_t k) const;
};

/// The positional scene files and --generate, --seed, --count, --first (`batch`, `crosscheck`).
void add_scene_source_options(CLI::App* cmd, SceneSource& source);

/// A shard "I/N" (0 <= I < N): the positions k of [0, count) with k % N == I. Empty optional
/// when the text is not a shard, with `problem` saying why.
struct Shard {
  std::uint64_t index = 0;
  std::uint64_t of = 1;
};
std::optional<Shard> parse_shard(const std::string& text, std::string& problem);

}  // namespace cagecheck::cli
