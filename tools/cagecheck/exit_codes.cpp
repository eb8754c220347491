#include "exit_codes.hpp"

#include <map>
#include <vector>

namespace cagecheck::cli {

std::string exit_codes_help(const std::string& command) {
  using Lines = std::vector<std::string>;
  const std::map<std::string, Lines> own = {
      {"verify",
       {"  0  caged (proven)", "  1  escapes (proven, with a validated witness)",
        "  2  invalid: the object overlaps a robot or obstacle at its pose, or the input is "
        "malformed",
        "  3  undecided: neither proof within the limits (the report says which limit)",
        "  4  immobilized: the touching robots leave no motion at all",
        "  5  closed-at-samples (--mode sampled; proves nothing)",
        "  6  open-at-samples (--mode sampled; proves nothing)"}},
      {"margin",
       {"  0  the scene is caged and the margin's lower bound proven (the upper bound when found)",
        "  1  the object escapes: there is no cage to measure",
        "  2  malformed or unreadable input",
        "  3  the scene itself is not proven caged: no lower bound"}},
      {"energy",
       {"  0  a bracket on the escape energy proven (or it is 0, or infinite: the object is caged)",
        "  2  malformed or unreadable input, or the object overlaps a robot or obstacle at its "
        "pose",
        "  3  the scene itself is undecided, or no bracket within the limits"}},
      {"region",
       {"  0  the region computed (its cells caged, escaping, overlapping or undecided)",
        "  2  malformed or unreadable input, or the object overlapping another robot or an "
        "obstacle"}},
      {"report",
       {"  0  caged", "  1  escapes", "  2  invalid scene or unwritable output", "  3  undecided",
        "  4  immobilized"}},
      {"validate",
       {"  0  the witness is a valid escape",
        "  1  the witness is rejected (the reason is printed)",
        "  2  the scene or witness file is malformed or unreadable"}},
      {"decentral",
       {"  0  closed (the test's claim, not a proof)", "  1  open",
        "  2  malformed or unreadable input"}},
      {"verify-trajectory",
       {"  0  closure proven at some frame and at every later one",
        "  1  closure proven, then a later frame escapes", "  2  malformed or unreadable input",
        "  3  closure never proven, or a later frame undecided (or, with --continuous, a later "
        "interval not proven)"}},
      {"import",
       {"  0  the scene file written (or printed)",
        "  2  an unreadable or malformed drawing or mask, a shape a scene cannot hold (the "
        "element and why), or an unwritable output"}},
      {"check",
       {"  0  the scene is valid: verify will not refuse it",
        "  2  malformed or unreadable, outside the supported range, or the object overlapping a "
        "robot or obstacle"}},
      {"batch",
       {"  0  every scene has its line (its verdict, or the error that kept it from one)",
        "  2  an unreadable scene list, or an output that cannot be written",
        "  130 interrupted (Ctrl-C): the lines so far are kept; --resume goes on"}},
      {"simulate",
       {"  0  done",
        "  2  malformed input, a scene the controllers cannot use, or an unwritable output"}},
  };
  std::string out = "Exit codes:\n";
  const auto it = own.find(command);
  if (it != own.end()) {
    for (const std::string& l : it->second) out += l + "\n";
  } else {
    out += "  0  done\n  2  malformed or unreadable input, or an unwritable output\n";
  }
  if (it != own.end() && command != "report" && command != "simulate" && command != "check" &&
      command != "batch") {
    out += "     (2 also: an output path that cannot be written)\n";
  }
  out += "  64 usage error (unknown command or option, bad option value)\n";
  out += "  70 internal error (a bug: please report it with the scene file)\n";
  if (command != "batch") {
    out +=
        command == "crosscheck" || command == "verify-trajectory"
            ? "  130 interrupted (Ctrl-C): stopped at once; what was printed is kept\n"
            : "  130 interrupted (Ctrl-C): stopped at once; no output file is left half-written\n";
  }
  return out;
}

}  // namespace cagecheck::cli
