// Properties of the escape energy (docs/testing.md) on U-shaped wells of random height, width
// and wall thickness under gravity a little off vertical: the bracket is ordered, its upper
// bound is the rise of a witness the validator accepts, and no escape found independently, by
// RRT-Connect planning with its own floating-point collision test (tools/bench/rrt_witness.*),
// rises less than the proven lower bound.
#include "support/fraction.hpp"
#include "support/property_support.hpp"

#include "rrt_witness.hpp"

#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/quality/escape_energy.hpp>

#include <sstream>

using namespace cagecheck;
using namespace cagecheck::testing;

namespace {

Scene random_well() {
  const int height = *rc::gen::inRange(2, 9);       // in quarters: walls 1/2 to 2 high
  const int half_width = *rc::gen::inRange(6, 12);  // in quarters: inner half-width 1.5 to 2.75
  const int thick = *rc::gen::inRange(1, 5);        // in quarters
  // Built with a stream: GCC 12 warns falsely (-Wrestrict) on long chains of string +.
  std::ostringstream y;
  const auto q = [](int v) {
    std::ostringstream t;
    t << '"' << v << "/4\"";
    return t.str();
  };
  const auto rect = [&](int x0, const std::string& y0, int x1, const std::string& y1) {
    y << "  - vertices: [[" << q(x0) << ", " << y0 << "], [" << q(x1) << ", " << y0 << "], ["
      << q(x1) << ", " << y1 << "], [" << q(x0) << ", " << y1 << "]]\n";
  };
  const int in = half_width, out = half_width + thick;
  y << "object:\n  vertices: [[-0.5, 0], [0.5, 0], [0.5, 1], [-0.5, 1]]\nrobots: []\n"
    << "obstacles:\n";
  rect(-out - 4, "-1", out + 4, "0");
  rect(-out, "0", -in, q(height));
  rect(in, "0", out, q(height));
  return parse_scene(y.str(), "well.yaml");
}

}  // namespace

TEST_CASE("properties: energy bounds are ordered and no RRT escape rises less than the lower",
          "[property][energy][slow]") {
  property("energy: lower <= upper, the upper's witness valid, RRT-Connect's rise >= lower", 3, [] {
    const Scene well = random_well();
    EnergyOptions o;
    o.gravity = Point2{test::fraction(*rc::gen::inRange(-2, 3), 10), Rational(-1)};
    o.tolerance = 0.25;
    o.verify.max_arcs = 512;
    o.verify.time_limit = 10;
    const EnergyReport r = escape_energy(well, o);
    RC_PRE(r.lower.has_value() && r.upper.has_value());
    const bool ordered = *r.lower <= *r.upper;
    RC_ASSERT(ordered);
    const Scene centered = centered_on_mass(well);
    const Point2 up{-o.gravity.x, -o.gravity.y};
    if (r.witness) {
      RC_ASSERT(validate_witness(centered, *r.witness, centered.threshold).valid);
      const bool exact = witness_rise(*r.witness, up) == *r.upper;
      RC_ASSERT(exact);
    }
    const auto rrt = bench::rrt_escape_witness(centered, 0.02, 1.5, 1);
    if (rrt) {
      const Rational rise = witness_rise(*rrt, up);
      const bool above = rise >= *r.lower;
      RC_ASSERT(above);
    }
  });
}
