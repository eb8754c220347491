// Strict JSON syntax for scene files named *.json: the scene reader reads YAML, which accepts
// more than JSON (trailing commas, comments, unquoted words), so a file that claims to be JSON is
// checked against JSON's own grammar first (nlohmann's parser; numbers too large for a double
// are JSON, and are left to the scene reader's range check).
#pragma once

#include <optional>
#include <string>

namespace cagecheck::detail {

struct JsonSyntaxProblem {
  int line = 1;
  int column = 1;
  std::string message;
};

/// The first place where `text` is not JSON, or nothing.
std::optional<JsonSyntaxProblem> json_syntax_problem(const std::string& text);

}  // namespace cagecheck::detail
