// energy's report (docs/cli.md). Energies per unit mass are exact; heights are rounded outwards
// (a lower bound down, an upper bound up); the JSON keys are a contract.
#include <cagecheck/io/energy_report.hpp>

#include "io/report_numbers.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace cagecheck {
namespace {

using nlohmann::json;

using detail::earlier_arcs_words;
using detail::earlier_escapes_words;
using detail::exact_json;
using detail::short_number;

// The height of a rise, rounded outwards: below for a lower bound, above for an upper one.
double height(const EnergyReport& r, const Rational& rise, bool lower) {
  const double h = to_double(rise / (lower ? r.gravity_upper : r.gravity_lower));
  return lower ? std::nextafter(h, -INFINITY) : std::nextafter(h, INFINITY);
}

json bound(const EnergyReport& r, const std::optional<Rational>& v, bool lower,
           const std::optional<Rational>& mass) {
  if (!v) return nullptr;
  json b{{"per_unit_mass", exact_json(*v)}, {"height", *v == 0 ? 0.0 : height(r, *v, lower)}};
  if (mass) b["joules"] = exact_json(*mass * *v);
  return b;
}

json peak(const EnergyReport& r) {
  if (!r.witness) return nullptr;
  const WitnessPose& p = r.witness->poses[r.peak];
  return {{"pose", r.peak},
          {"position", {to_string(p.position.x), to_string(p.position.y)}},
          {"theta", p.theta}};
}

std::string energy_text(const EnergyReport& r, const Rational& v, bool lower,
                        const std::optional<Rational>& mass) {
  std::string s = "height " + short_number(v == 0 ? 0.0 : height(r, v, lower)) +
                  ", energy per unit mass " + short_number(to_double(v)) + " (exact " +
                  to_string(v) + ")";
  if (mass) s += ", " + short_number(to_double(*mass * v)) + " J";
  return s;
}

}  // namespace

std::string energy_report_json(const EnergyReport& r, const std::optional<Rational>& mass) {
  json doc{{"verdict", verdict_name(r.verdict)},
           {"center_of_mass", {to_string(r.center_of_mass.x), to_string(r.center_of_mass.y)}},
           {"energy",
            {{"lower", bound(r, r.lower, true, mass)},
             {"upper", bound(r, r.upper, false, mass)},
             {"witness_peak", peak(r)},
             {"infinite", r.infinite},
             {"zero", r.zero}}},
           {"verifies", r.verifies},
           {"verifies_from_earlier_arcs", r.verifies_from_earlier_arcs},
           {"verifies_from_earlier_escapes", r.verifies_from_earlier_escapes},
           {"seconds", r.seconds}};
  if (r.lower && r.upper && *r.upper > 0)
    doc["energy"]["relative_width"] = to_double((*r.upper - *r.lower) / *r.upper);
  if (!r.note.empty()) doc["note"] = r.note;
  return doc.dump(2) + "\n";
}

std::string energy_report_text(const EnergyReport& r, const std::optional<Rational>& mass) {
  std::ostringstream s;
  s << "verdict          " << verdict_name(r.verdict) << "\n";
  s << "  center of mass  (" << to_string(r.center_of_mass.x) << ", "
    << to_string(r.center_of_mass.y) << ")\n";
  if (r.infinite) s << "  escape energy   infinite: the object is caged\n";
  if (r.zero) s << "  escape energy   0: an escape that never lifts the center of mass\n";
  if (r.lower && !r.zero) {
    s << "  energy at least " << energy_text(r, *r.lower, true, mass)
      << ": below it the object is proven caged, so every escape lifts its center of mass more\n";
  }
  if (r.upper && !r.zero) {
    s << "  energy at most  " << energy_text(r, *r.upper, false, mass)
      << ": a validated escape whose highest pose (pose " << r.peak << ") is that high\n";
  }
  if (r.lower && r.upper && *r.upper > 0) {
    s << "  bracket width   " << short_number(100 * to_double((*r.upper - *r.lower) / *r.upper))
      << "% of the upper bound\n";
  }
  if (!r.note.empty()) s << "  note            " << r.note << "\n";
  s << "  verifies        " << r.verifies << " in " << short_number(r.seconds) << " s"
    << earlier_arcs_words(r.verifies_from_earlier_arcs)
    << earlier_escapes_words(r.verifies_from_earlier_escapes) << "\n";
  return s.str();
}

}  // namespace cagecheck
