#include "witness/witness_end.hpp"

namespace cagecheck::detail {

void end_at_first_escape(EscapeWitness& w, const WitnessValidator& validator) {
  for (std::size_t i = 1; i + 1 < w.poses.size(); ++i) {
    if (!validator.ends_escape(w.poses[i])) continue;
    EscapeWitness cut;
    cut.poses.assign(w.poses.begin(), w.poses.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    cut.splits.assign(w.splits.begin(), w.splits.begin() + static_cast<std::ptrdiff_t>(i));
    if (validator.check(cut).valid) w = std::move(cut);
    return;
  }
}

}  // namespace cagecheck::detail
