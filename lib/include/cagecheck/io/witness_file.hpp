// The escape witness file: exact poses as JSON (docs/cli.md, `verify --witness`).
#pragma once

#include <cagecheck/witness/witness_validator.hpp>

#include <string>

namespace cagecheck {

/// An escape witness as JSON with exact coordinates and rotations (the `--witness` file).
std::string witness_json(const EscapeWitness& witness);

/// Reads a witness written by witness_json. Throws std::runtime_error naming what is wrong.
EscapeWitness witness_from_json(const std::string& text);

/// Reads witness text from `source` (a file's path, or a name such as "<witness text>"): another
/// cagecheck file (a scene given where the witness belongs) is named as such, and bad JSON is
/// located by line and column. Throws SceneError naming `source`.
EscapeWitness parse_witness(const std::string& text, const std::string& source);

/// Reads a witness file (the input guards of scene files: size, NUL bytes, the operating
/// system's reason when it cannot be opened), as parse_witness. Throws SceneError naming the
/// file.
EscapeWitness load_witness_file(const std::string& path);

}  // namespace cagecheck
