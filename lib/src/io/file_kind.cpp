#include "io/file_kind.hpp"

namespace cagecheck::detail {
namespace {

const char* name_of(FileKind kind) {
  switch (kind) {
    case FileKind::Scene:
      return "a scene file";
    case FileKind::Trajectory:
      return "a trajectory (written by cagecheck simulate)";
    case FileKind::Witness:
      return "an escape witness (written by cagecheck verify --witness)";
    case FileKind::VerifyReport:
      return "a verify report (written by cagecheck verify --json)";
  }
  return "a file";
}

const char* expected_name(FileKind kind) {
  switch (kind) {
    case FileKind::Scene:
      return "a scene";
    case FileKind::Trajectory:
      return "a trajectory";
    case FileKind::Witness:
      return "a witness";
    case FileKind::VerifyReport:
      return "a verify report";
  }
  return "another file";
}

// Where a file of `kind` is read.
const char* used_by(FileKind kind) {
  switch (kind) {
    case FileKind::Scene:
      return "verify, render and the other commands take scenes; validate takes the scene first "
             "and the witness second";
    case FileKind::Trajectory:
      return "verify-trajectory checks it, and render --frame K draws its frame K";
    case FileKind::Witness:
      return "validate SCENE WITNESS checks it";
    case FileKind::VerifyReport:
      return "it is an output; verify reads the scene it was made from";
  }
  return "";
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
  return std::string("this is ") + name_of(kind) + ", not " + expected_name(expected) + " (" +
         used_by(kind) + ")";
}

}  // namespace cagecheck::detail
