// The paper's Proposition 2 taken literally (sampled mode): slices every 360/K degrees, the
// start's component tracked by overlap of consecutive slices, the rotation limits theta+ and
// theta- of the paper's Fig. 9. It proves nothing between samples. Internal.
#pragma once

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/closure/verify_options.hpp>

#include <chrono>

namespace cagecheck::detail {

VerifyReport verify_sampled(const Scene& scene, const VerifyOptions& options,
                            const std::optional<Rational>& threshold,
                            std::chrono::steady_clock::time_point started);

}  // namespace cagecheck::detail
