// What kind of cagecheck file a text is (a scene, a trajectory, an escape witness, a verify
// report), so that a reader given the wrong one says what it was given and what it expected,
// instead of naming the first key it does not know (`verify TRAJ` once said "unknown key
// 'format'").
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace cagecheck::detail {

enum class FileKind { Scene, Trajectory, Witness, VerifyReport };

/// The kind `text` looks like, from its first document's top-level keys; empty when it is none
/// of them (or unreadable).
std::optional<FileKind> file_kind(const std::string& text);
/// The same, of a document already read.
std::optional<FileKind> file_kind(const YAML::Node& root);

/// "this is a trajectory (written by cagecheck simulate), not a scene: ..." — `kind` read where
/// `expected` belongs, with where that kind of file goes instead.
std::string wrong_file_message(FileKind kind, FileKind expected);

}  // namespace cagecheck::detail
