// The escape witness file: exact poses as JSON (docs/cli.md, `verify --witness`).
#pragma once

#include <cagecheck/witness/witness_validator.hpp>

#include <string>

namespace cagecheck {

/// An escape witness as JSON with exact coordinates and rotations (the `--witness` file).
std::string witness_json(const EscapeWitness& witness);

/// Reads a witness written by witness_json. Throws std::runtime_error naming what is wrong.
EscapeWitness witness_from_json(const std::string& text);

/// Reads a witness file (the input guards of scene files: size, NUL bytes, the operating
/// system's reason when it cannot be opened). Throws SceneError naming the file.
EscapeWitness load_witness_file(const std::string& path);

}  // namespace cagecheck
