// Where a witness ends: at its first pose beyond the escape radius.
#pragma once

#include <cagecheck/witness/witness_validator.hpp>

namespace cagecheck::detail {

/// Cuts a valid witness after its first pose beyond the escape radius (the threshold, or
/// M + rho without one): a planner's path may go on past it and wander (one went to
/// (5.86, 2.79), then back to (5.57, 0)). Every prefix of a valid path is collision-free, so the
/// cut path is valid when its last pose ends an escape; it is checked again all the same, and the
/// witness is kept whole if that check fails.
void end_at_first_escape(EscapeWitness& witness, const WitnessValidator& validator);

}  // namespace cagecheck::detail
