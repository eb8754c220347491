// margin's report (docs/cli.md). Bounds are given exactly (rational text) and as numbers; the
// JSON keys are a contract.
#include <cagecheck/io/margin_report.hpp>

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

json bound(const std::optional<Rational>& v) {
  return v ? exact_json(*v) : json(nullptr);
}

std::string exact_number(const Rational& v) {
  return short_number(to_double(v)) + " (exact " + to_string(v) + ")";
}

double degrees(double radians) {
  return radians * 180.0 / M_PI;
}

// The breaking perturbation as each robot's displacement, exact.
json perturbation(const MarginReport& r, const Scene& scene) {
  if (!r.breaking) return nullptr;
  json moves = json::array();
  for (std::size_t i = 0; i < scene.robots.size() && i < r.breaking->robots.size(); ++i) {
    const Point2& a = scene.robots[i].center;
    const Point2& b = r.breaking->robots[i].center;
    moves.push_back({{"robot", i}, {"dx", to_string(b.x - a.x)}, {"dy", to_string(b.y - a.y)}});
  }
  return moves;
}

json robots_json(const MarginReport& r) {
  json out = json::array();
  for (const RobotMargin& m : r.robots) {
    out.push_back({{"robot", m.robot},
                   {"without", verdict_name(m.without)},
                   {"essential", m.without == Verdict::Escapes},
                   {"dispensable", proves_closure(m.without)},
                   {"lower", bound(m.lower)},
                   {"upper", bound(m.upper)}});
  }
  return out;
}

json clearance_json(const EscapeClearance& c) {
  return {{"lower", bound(c.lower)},
          {"upper", bound(c.upper)},
          {"upper_verdict", c.upper ? json(verdict_name(c.upper_verdict)) : json(nullptr)},
          {"witness_poses", c.witness.poses.size()}};
}

}  // namespace

std::string margin_report_json(const MarginReport& r, const Scene& scene) {
  json margin{{"lower", bound(r.lower)},
              {"upper", bound(r.upper)},
              {"perturbation", perturbation(r, scene)},
              {"upper_robot", r.upper_robot ? json(*r.upper_robot) : json(nullptr)}};
  if (r.lower && r.upper && *r.upper > 0)
    margin["relative_width"] = to_double((*r.upper - *r.lower) / *r.upper);
  json doc{{"verdict", verdict_name(r.verdict)},
           {"margin", margin},
           {"obstacles", r.obstacles},
           {"verifies", r.verifies},
           {"verifies_from_earlier_arcs", r.verifies_from_earlier_arcs},
           {"verifies_from_earlier_escapes", r.verifies_from_earlier_escapes},
           {"seconds", r.seconds}};
  if (r.critical) {
    doc["critical"] = {{"shrink", bound(r.critical->shrink)},
                       {"theta_degrees", degrees(r.critical->theta)},
                       {"clearance", r.critical->clearance},
                       {"element", r.critical->element}};
  }
  if (!r.robots.empty()) doc["essential"] = robots_json(r);
  if (r.clearance) doc["clearance"] = clearance_json(*r.clearance);
  if (!r.note.empty()) doc["note"] = r.note;
  return doc.dump(2) + "\n";
}

namespace {

void robots_text(std::ostringstream& s, const MarginReport& r) {
  for (const RobotMargin& m : r.robots) {
    s << "  robots[" << m.robot << "]       ";
    if (m.without == Verdict::Escapes) {
      s << "essential (without it the object escapes)";
    } else if (proves_closure(m.without)) {
      s << "dispensable (without it the object is still " << verdict_name(m.without) << ")";
    } else {
      s << "not known to be essential (without it: " << verdict_name(m.without) << ")";
    }
    if (m.lower) s << "; alone it may drift at least " << short_number(to_double(*m.lower));
    if (m.upper) s << ", at most " << short_number(to_double(*m.upper));
    s << "\n";
  }
}

void clearance_text(std::ostringstream& s, const EscapeClearance& c) {
  s << "  clearance at least " << exact_number(c.lower)
    << ": every robot radius grown by it, the object still escapes (proven, with a validated "
       "witness), so robots that keep within it of their places cannot stop that escape\n";
  if (c.upper) {
    s << "  clearance at most  " << exact_number(*c.upper) << ": grown by it, verify finds the "
      << "object " << verdict_name(c.upper_verdict)
      << (c.upper_verdict == Verdict::Invalid ? " (a robot overlaps it)" : "") << "\n";
  }
}

}  // namespace

std::string margin_report_text(const MarginReport& r) {
  std::ostringstream s;
  s << "verdict          " << verdict_name(r.verdict) << "\n";
  const std::string who = r.obstacles ? "every robot radius reduced and every obstacle eroded by it"
                                      : "every robot radius reduced by it";
  if (r.lower) {
    s << "  margin at least " << exact_number(*r.lower) << ": " << who
      << ", the object is still proven caged, so robots" << (r.obstacles ? " and obstacles" : "")
      << " that keep within it of their places keep the object caged\n";
  }
  if (r.upper) {
    s << "  margin at most  " << exact_number(*r.upper)
      << ": robots moved by no more than it let the object escape (proven, with a validated "
         "witness)";
    if (r.upper_robot) s << "; robots[" << *r.upper_robot << "] alone moved";
    s << "\n";
  }
  if (r.lower && r.upper && *r.upper > 0) {
    s << "  bracket width   " << short_number(100 * to_double((*r.upper - *r.lower) / *r.upper))
      << "% of the upper bound\n";
  }
  if (r.critical) {
    s << "  critical        the cage shrunk by " << short_number(to_double(r.critical->shrink))
      << " gives first at orientation " << short_number(degrees(r.critical->theta))
      << " deg, where its escape passes " << r.critical->element << " at about "
      << short_number(r.critical->clearance) << "\n";
  }
  robots_text(s, r);
  if (r.clearance) clearance_text(s, *r.clearance);
  if (!r.note.empty()) s << "  note            " << r.note << "\n";
  s << "  verifies        " << r.verifies << " in " << short_number(r.seconds) << " s"
    << earlier_arcs_words(r.verifies_from_earlier_arcs)
    << earlier_escapes_words(r.verifies_from_earlier_escapes) << "\n";
  return s.str();
}

}  // namespace cagecheck
