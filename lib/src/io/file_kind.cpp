#include "io/file_kind.hpp"

namespace cagecheck::detail {
namespace {

// What each kind is called, what it is when expected, and where it goes instead.
struct KindWords {
  const char* what;
  const char* expected;
  const char* used_by;
};

KindWords words_of(FileKind kind) {
  switch (kind) {
    case FileKind::Scene:
      return {"a scene file", "a scene",
              "verify, render and the other commands take scenes; validate takes the scene first "
              "and the witness second"};
    case FileKind::Trajectory:
      return {"a trajectory (written by cagecheck simulate)", "a trajectory",
              "verify-trajectory checks it, and render --frame K draws its frame K"};
    case FileKind::Witness:
      return {"an escape witness (written by cagecheck verify --witness)", "a witness",
              "validate SCENE WITNESS checks it"};
    case FileKind::VerifyReport:
      return {"a verify report (written by cagecheck verify --json)", "a verify report",
              "it is an output; verify reads the scene it was made from"};
  }
  return {"a file", "another file", ""};
}

}  // namespace

std::optional<FileKind> file_kind(const std::string& text) {
  try {
    return file_kind(YAML::Load(text));  // the first document; JSON is YAML
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::optional<FileKind> file_kind(const YAML::Node& root) {
  if (!root.IsMap()) return std::nullopt;
  try {
    if (root["format"] && root["format"].IsScalar()) {
      const std::string format = root["format"].Scalar();
      if (format == "cagecheck-trajectory") return FileKind::Trajectory;
      if (format == "cagecheck-witness/1") return FileKind::Witness;
    }
    if (root["object"] && root["robots"]) return FileKind::Scene;
    if (root["verdict"] && root["certified"]) return FileKind::VerifyReport;
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::string wrong_file_message(FileKind kind, FileKind expected) {
  const KindWords given = words_of(kind);
  return std::string("this is ") + given.what + ", not " + words_of(expected).expected + " (" +
         given.used_by + ")";
}

}  // namespace cagecheck::detail
