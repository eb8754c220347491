#include "enum_options.hpp"
#include "option_checks.hpp"

#include <utility>
#include <vector>

namespace cagecheck::cli {
namespace {

template <class Enum>
using Names = std::vector<std::pair<std::string, Enum>>;

// The option takes one of `names`; its default shown is the name of the target's value.
template <class Enum>
CLI::Option* add_enum_option(CLI::App* command, const std::string& flag, Enum& target,
                             const Names<Enum>& names, const std::string& help) {
  std::vector<std::string> keys;
  std::string shown;
  for (const auto& [name, value] : names) {
    keys.push_back(name);
    if (value == target) shown = name;
  }
  auto store = [&target, names](const std::string& text) {
    for (const auto& [name, value] : names) {
      if (name == text) target = value;
    }
  };
  return command->add_option_function<std::string>(flag, store, help)
      ->check(one_of(keys))
      ->default_str(shown);
}

}  // namespace

CLI::Option* add_variant_option(CLI::App* command, DecentralVariant& variant,
                                const std::string& help) {
  return add_enum_option(command, "--variant", variant,
                         Names<DecentralVariant>{{"sampled", DecentralVariant::Sampled},
                                                 {"min-width", DecentralVariant::MinWidth}},
                         help);
}

CLI::Option* add_mode_option(CLI::App* command, VerifyMode& mode, const std::string& help) {
  return add_enum_option(
      command, "--mode", mode,
      Names<VerifyMode>{{"certified", VerifyMode::Certified}, {"sampled", VerifyMode::Sampled}},
      help);
}

CLI::Option* add_closure_option(CLI::App* command, ClosureTest& test, const std::string& help) {
  return add_enum_option(
      command, "--closure", test,
      Names<ClosureTest>{{"exact", ClosureTest::Exact}, {"decentral", ClosureTest::Decentral}},
      help);
}

}  // namespace cagecheck::cli
