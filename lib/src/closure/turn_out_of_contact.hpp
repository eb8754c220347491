// Leaving a contact by turning (docs/theory.md, "Contact at the start"): where the object touches
// a robot at its pose and no translation leaves the contacts, a small exact turn the validator's
// exact contact rule accepts (contact_turn.hpp) takes it to a pose with room around it; an escape
// proven from there, after that turn, is an escape from the start. (Cages need no such help: the
// outer bound, which alone proves them, does not care about contacts.)
#pragma once

#include <cagecheck/closure/verify.hpp>

#include <chrono>
#include <optional>

namespace cagecheck::detail {

/// After a certified run that ended undecided with `start_in_contact`: a proven escape (the turn
/// first, then the turned scene's witness, validated whole), or nothing. Shares the run's time
/// limit (`started`).
std::optional<VerifyReport> verify_after_turning(const Scene& scene, const VerifyOptions& options,
                                                 const std::optional<Rational>& threshold,
                                                 std::chrono::steady_clock::time_point started);

}  // namespace cagecheck::detail
