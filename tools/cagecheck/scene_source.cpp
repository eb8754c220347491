#include "scene_source.hpp"
#include "option_checks.hpp"

#include <cagecheck/scene/generate.hpp>

#include <stdexcept>

namespace cagecheck::cli {
namespace {

std::string family_of(const SceneSource& s, std::uint64_t number) {
  const auto& families = generator_families();
  return s.generate == "all" ? families[number % families.size()] : s.generate;
}

}  // namespace

std::size_t SceneSource::size() const {
  return generate.empty() ? files.size() : static_cast<std::size_t>(count);
}

std::uint64_t SceneSource::number(std::size_t k) const {
  return generate.empty() ? k : first + k;
}

Scene SceneSource::load(std::size_t k) const {
  return load_origin(origin(k), number(k));
}

SceneOrigin SceneSource::origin(std::size_t k) const {
  if (generate.empty()) return SceneOrigin{files[k], "", 0};
  return SceneOrigin{"", family_of(*this, number(k)), seed};
}

void add_scene_source_options(CLI::App* cmd, SceneSource& source) {
  std::vector<std::string> family_names = generator_families();
  family_names.push_back("all");
  cmd->add_option("scenes", source.files, "Scene files");
  cmd->add_option("--generate", source.generate, "Generate scenes of this family instead (or all)")
      ->check(one_of(family_names));
  cmd->add_option("--seed", source.seed, "Seed for --generate")->capture_default_str();
  cmd->add_option("--count", source.count, "Number of scenes for --generate")
      ->capture_default_str();
  cmd->add_option("--first", source.first, "Number of the first generated scene (to split a run)")
      ->capture_default_str();
}

std::optional<Shard> parse_shard(const std::string& text, std::string& problem) {
  const std::size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    const unsigned long long i = std::stoull(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("not a number");
    const std::string rest = text.substr(slash + 1);
    const unsigned long long n = std::stoull(rest, &used);
    if (used != rest.size() || text[0] == '-' || rest[0] == '-') throw std::invalid_argument("");
    if (n == 0 || i >= n) {
      problem = "--shard " + text + ": I must be below N (I from 0 to N - 1)";
      return std::nullopt;
    }
    return Shard{i, n};
  } catch (const std::exception&) {
    problem = "--shard " + text + ": expected I/N, two whole numbers with 0 <= I < N";
    return std::nullopt;
  }
}

}  // namespace cagecheck::cli
