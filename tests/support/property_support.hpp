// RapidCheck properties over generated scenes (docs/testing.md). Each property runs a bounded
// number of cases in the normal suite and prints its seed; CAGECHECK_PROPERTY_SCALE multiplies
// the counts (100 for a long run, 0.5 under sanitizers), RC_PARAMS="seed=..." repeats a run.
#pragma once

#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/scene/scene.hpp>

#include <rapidcheck.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

namespace cagecheck {

// Shown by RapidCheck for a counterexample: the scene as a file that reproduces it.
inline void showValue(const Scene& scene, std::ostream& os) {
  os << "\n" << scene_to_yaml(scene);
}

}  // namespace cagecheck

namespace cagecheck::testing {

inline double property_scale() {
  const char* text = std::getenv("CAGECHECK_PROPERTY_SCALE");
  const double scale = text ? std::atof(text) : 1.0;
  return scale > 0 ? scale : 1.0;
}

/// Checks `testable` on `cases` cases (times the scale, at least one) as a Catch2 section. The
/// seed is RC_PARAMS's when given, else RapidCheck's random one, mixed with the description so
/// that properties draw different scenes; it is printed either way, and the same RC_PARAMS seed
/// repeats the whole run.
/// `discard_ratio`: how many discarded cases (RC_PRE) per success it may take before giving up,
/// for properties about scenes that are rare among the generated ones (cages).
template <typename Testable>
void property(const std::string& description, int cases, Testable&& testable,
              int discard_ratio = 10) {
  SECTION(description) {
    rc::detail::TestParams params = rc::detail::configuration().testParams;
    params.maxDiscardRatio = discard_ratio;
    const std::uint64_t base = params.seed;
    params.seed = base ^ std::hash<std::string>{}(description);
    params.maxSuccess = std::max(1, static_cast<int>(cases * property_scale()));
    std::cout << "property \"" << description << "\": " << params.maxSuccess
              << " cases (RC_PARAMS=\"seed=" << base << "\" repeats them)" << std::endl;
    const rc::detail::TestResult result =
        rc::detail::checkProperty(rc::detail::toProperty(std::forward<Testable>(testable)),
                                  rc::detail::TestMetadata{description, description}, params);
    std::ostringstream message;
    rc::detail::printResultMessage(result, message);
    std::cout << "  " << message.str() << std::endl;
    // What was really checked: cases that met every precondition (RC_PRE discards the others;
    // a property that discards too many gives up, and fails).
    if (result.template is<rc::detail::SuccessResult>()) {
      std::cout << "  checked " << result.template get<rc::detail::SuccessResult>().numSuccess
                << " cases that met the preconditions" << std::endl;
    }
    INFO(message.str());
    CHECK(result.template is<rc::detail::SuccessResult>());
  }
}

/// Exact rotations ((m^2 - n^2), 2mn) / (m^2 + n^2) from Pythagorean triples, 0 <= n < m < 9:
/// angles from 0 to just under 90 degrees with small denominators.
inline ExactRotation pythagorean_rotation() {
  const int m = *rc::gen::inRange(1, 9);
  const int n = *rc::gen::inRange(0, m);
  const Rational d = m * m + n * n;
  const Rational c = Rational(m * m - n * n) / d, s = Rational(2 * m * n) / d;
  const double angle = std::atan2(to_double(s), to_double(c));  // for display only
  return ExactRotation{c, s, angle, angle};
}

/// Generated scenes of every family (docs/generator.md), shrinking by removing robots one at a
/// time, so that a counterexample comes out with the fewest robots that still fail.
inline rc::Gen<Scene> generated_scenes() {
  return rc::Gen<Scene>([](const rc::Random& random, int) {
    rc::Random r = random;
    const auto& families = generator_families();
    const std::uint64_t family = r.next() % families.size();
    const std::uint64_t index = r.next() % 1000000;
    Scene scene = generate_scene(families[family], 77, index);
    return rc::shrinkable::shrinkRecur(std::move(scene), [](const Scene& s) {
      std::vector<Scene> fewer;
      for (std::size_t i = 0; s.robots.size() > 1 && i < s.robots.size(); ++i) {
        Scene t = s;
        t.robots.erase(t.robots.begin() + static_cast<long>(i));
        t.name += " without robot " + std::to_string(i);
        fewer.push_back(std::move(t));
      }
      return rc::seq::fromContainer(std::move(fewer));
    });
  });
}

}  // namespace cagecheck::testing
