#include "usage_hint.hpp"

#include <cagecheck/io/nearest_name.hpp>

namespace cagecheck::cli {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::optional<std::string> usage_hint(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return std::nullopt;
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return std::nullopt;
  std::vector<std::string> commands;
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands.push_back(sub->get_name());
    if (sub->get_name() == first) command = sub;
  }
  if (!command) {
    const auto near = nearest_name(first, commands);
    return "unknown command '" + first + "'" + (near ? "; did you mean '" + *near + "'?" : "") +
           "\ncommands: " + joined(commands) + "\n(cagecheck --help describes them)";
  }
  std::vector<std::string> options;
  for (const CLI::Option* o : command->get_options()) {
    for (const std::string& l : o->get_lnames()) options.push_back("--" + l);
    for (const std::string& s : o->get_snames()) options.push_back("-" + s);
  }
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9') || arg[1] == '.')
      continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (command->get_option_no_throw(name)) continue;
    const auto near = nearest_name(name, options);
    return "cagecheck " + first + ": unknown option '" + name + "'" +
           (near ? "; did you mean '" + *near + "'?" : "") + "\n(cagecheck " + first +
           " --help lists its options)";
  }
  return std::nullopt;
}

}  // namespace cagecheck::cli
