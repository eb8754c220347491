// Reports of the decentralized test (docs/cli.md).
#include <cagecheck/io/decentral_report.hpp>

#include <cagecheck/geometry/number_text.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cagecheck {

std::string decentral_report_json(const DecentralReport& r) {
  nlohmann::json robots = nlohmann::json::array();
  for (const RobotResult& x : r.robots) {
    nlohmann::json open = nlohmann::json::array();
    for (double a : x.pair.open_orientations) open.push_back(a);
    robots.push_back({{"robot", x.robot},
                      {"clear_of_object", x.clear_of_object},
                      {"successor", x.pair.successor},
                      {"pair_closed", x.pair.closed},
                      {"open_orientations", open}});
  }
  nlohmann::json preconditions = nlohmann::json::array();
  for (const DecentralPrecondition& p : r.preconditions) {
    preconditions.push_back({{"name", p.name}, {"met", p.met}, {"reason", p.reason}});
  }
  const nlohmann::json doc{
      {"verdict", r.closed ? "closed" : "open"},
      {"preconditions_met", r.preconditions_met()},
      {"preconditions", preconditions},
      {"variant", r.variant == DecentralVariant::Sampled ? "sampled" : "min-width"},
      {"dtheta_degrees", r.variant == DecentralVariant::Sampled ? nlohmann::json(r.dtheta_degrees)
                                                                : nlohmann::json(nullptr)},
      {"min_width", r.min_width},
      {"polar_order", r.polar_order},
      {"robots", robots},
      {"seconds", r.seconds}};
  return doc.dump(2) + "\n";
}

std::string decentral_report_text(const DecentralReport& r) {
  std::ostringstream s;
  s << "decentralized test  " << (r.closed ? "closed" : "open") << " ("
    << (r.variant == DecentralVariant::Sampled
            ? "sampled every " + number_text(r.dtheta_degrees) + " deg"
            : std::string("min-width gap rule"))
    << "; not a proof: compare with verify)\n";
  if (r.preconditions_met()) {
    s << "  preconditions    met (at least three robots around the object, none in a hole, no "
         "obstacles)\n";
  } else {
    s << "  preconditions    NOT MET: the test's answer means little for this scene\n";
    for (const DecentralPrecondition& p : r.preconditions) {
      if (!p.met) s << "    " << p.name << ": " << p.reason << "\n";
    }
  }
  s << "  min width w      " << r.min_width << "\n";
  // Columns padded to the widest robot name, so that they line up past robots[9].
  std::size_t widest = 0;
  for (const RobotResult& x : r.robots) {
    widest =
        std::max({widest, std::to_string(x.robot).size(), std::to_string(x.pair.successor).size()});
  }
  const auto name = [widest](std::size_t i) {
    const std::string n = "robots[" + std::to_string(i) + "]";
    return n + std::string(widest + 8 - n.size(), ' ');
  };
  for (const RobotResult& x : r.robots) {
    s << "  " << name(x.robot) << "  (A) " << (x.clear_of_object ? "clear,      " : "PENETRATED, ")
      << "pair with " << name(x.pair.successor) << " " << (x.pair.closed ? "closed" : "open");
    if (!x.pair.open_orientations.empty()) {
      s << " at " << x.pair.open_orientations.size() << " sample(s), first "
        << x.pair.open_orientations.front() * 180 / M_PI << " deg";
    }
    s << "\n";
  }
  s << "  time             " << r.seconds << " s\n";
  return s.str();
}

}  // namespace cagecheck
