// Reports for people (text) and programs (JSON) (docs/cli.md).
#pragma once

#include <cagecheck/decentralized.hpp>
#include <cagecheck/slice.hpp>
#include <cagecheck/verify.hpp>
#include <cagecheck/witness.hpp>

#include <string>

namespace cagecheck {

/// The slice report as a JSON document (keys documented in docs/cli.md).
std::string slice_report_json(const SliceReport& report);

/// The slice report as text for people.
std::string slice_report_text(const SliceReport& report);

/// The verify report as a JSON document (keys documented in docs/cli.md: a contract).
std::string verify_report_json(const VerifyReport& report);

/// The verify report as text for people.
std::string verify_report_text(const VerifyReport& report);

/// The decentralized test's report as JSON (docs/cli.md) and as text.
std::string decentral_report_json(const DecentralReport& report);
std::string decentral_report_text(const DecentralReport& report);

/// An escape witness as JSON with exact coordinates and rotations (the `--witness` file).
std::string witness_json(const EscapeWitness& witness);

/// Reads a witness written by witness_json. Throws std::runtime_error naming what is wrong.
EscapeWitness witness_from_json(const std::string& text);

/// Reads a witness file (the input guards of scene files: size, NUL bytes, the operating
/// system's reason when it cannot be opened). Throws SceneError naming the file.
EscapeWitness load_witness_file(const std::string& path);

}  // namespace cagecheck
