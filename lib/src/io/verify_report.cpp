// Verify reports (docs/cli.md). The JSON keys are a contract.
#include <cagecheck/io/verify_report.hpp>

#include <cagecheck/geometry/number_text.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

std::string fixed(double v, int digits = 6) {
  return number_text(v, digits);
}

json witness_poses(const EscapeWitness& w) {
  json poses = json::array();
  for (const WitnessPose& p : w.poses)
    poses.push_back({to_double(p.position.x), to_double(p.position.y), p.theta});
  return poses;
}

}  // namespace

std::string verify_report_json(const VerifyReport& r) {
  json doc{{"verdict", verdict_name(r.verdict)},
           {"mode", r.mode == VerifyMode::Certified ? "certified" : "sampled"},
           {"certified", r.mode == VerifyMode::Certified},
           {"reference", {to_double(r.reference.x), to_double(r.reference.y)}},
           {"threshold", r.threshold ? json(to_double(*r.threshold)) : json(nullptr)},
           {"arcs", r.arcs},
           {"disc_vertices", r.disc_vertices},
           {"symmetry", r.symmetry},
           {"seconds", r.seconds}};
  if (!r.scene_name.empty()) doc["name"] = r.scene_name;
  if (!r.reason.empty()) doc["reason"] = r.reason;
  if (r.verdict == Verdict::Invalid) {
    json p = json::array();
    for (const Penetration& x : r.penetrations) p.push_back(x.element);
    doc["penetrates"] = p;
  }
  if (const auto& c = r.cage) {
    doc["orientations"] = {{"full_turn", c->full_turn},
                           {"full_period", c->full_period},
                           {"min", c->orientation_min},
                           {"max", c->orientation_max}};
    if (const auto& l = c->orientations_lower) {
      doc["orientations"]["reached"] = {{"full_turn", l->full_turn},
                                        {"full_period", l->full_period},
                                        {"min", l->min},
                                        {"max", l->max}};
    }
    doc["max_displacement"] = {{"lower", c->max_displacement_lower},
                               {"upper", c->max_displacement_upper}};
    if (c->bounds_gap) doc["bounds_gap"] = *c->bounds_gap;
    if (!c->bounds_note.empty()) doc["bounds_note"] = c->bounds_note;
    if (c->window > 0) doc["cage_window"] = c->window;
  }
  if (r.verdict == Verdict::Escapes && r.witness) doc["witness"] = witness_poses(*r.witness);
  if (const auto& u = r.unresolved) {
    doc["finest_arc"] = u->finest_arc;
    doc["finest_epsilon"] = u->finest_epsilon;
  }
  if (const auto& f = r.flattening) {
    doc["flattening"] = {
        {"tolerance", to_double(f->tolerance)},
        {"carried_by", f->carried_by.empty() ? json(nullptr) : json(f->carried_by)},
        {"inner", verdict_name(f->inner)},
        {"outer", f->outer ? json(verdict_name(*f->outer)) : json(nullptr)},
        {"pieces", f->pieces},
        {"inner_vertices", f->inner_vertices},
        {"outer_vertices", f->outer_vertices}};
  }
  return doc.dump(2) + "\n";
}

std::string verify_report_text(const VerifyReport& r) {
  std::ostringstream s;
  if (!r.scene_name.empty()) s << "name             " << r.scene_name << "\n";
  s << "verdict          " << verdict_name(r.verdict);
  if (r.mode == VerifyMode::Sampled) s << " (sampled mode: a claim about the samples, not a proof)";
  s << "\n";
  if (!r.reason.empty()) s << "  reason         " << r.reason << "\n";
  s << "  reference      (" << exact_or_number_text(r.reference.x) << ", "
    << exact_or_number_text(r.reference.y) << ")\n";
  s << "  threshold      " << (r.threshold ? to_string(*r.threshold) : std::string("inf")) << "\n";
  const CageBounds c = r.cage.value_or(CageBounds{});
  if (r.cage && proves_closure(r.verdict)) {
    s << "  orientations   " << orientations_text(c, r.symmetry) << "\n";
    s << "  displacement   the reference point can move at most " << fixed(c.max_displacement_upper)
      << " (and at least " << fixed(c.max_displacement_lower) << ")\n";
    if (c.bounds_gap) {
      s << "  bounds         " << fixed(*c.bounds_gap * 100, 3) << "% apart";
      if (!c.bounds_note.empty()) s << ": " << c.bounds_note;
      s << "\n";
    }
  }
  if (r.cage && r.verdict == Verdict::ClosedAtSamples) {
    // What the samples saw, no bound on the motion: nothing is known between them.
    if (c.full_turn) {
      s << "  orientations   tracked through every sample\n";
    } else {
      s << "  orientations   tracked from " << fixed(c.orientation_min * 180 / M_PI) << " to "
        << fixed(c.orientation_max * 180 / M_PI) << " deg, then no overlap with the next sample\n";
    }
    s << "  displacement   at most " << fixed(c.max_displacement_upper) << " at the samples\n";
  }
  if (r.verdict == Verdict::Escapes && r.witness) {
    const WitnessPose& last = r.witness->poses.back();
    s << "  witness        " << r.witness->poses.size() << " poses, validated; ends at ("
      << fixed(to_double(last.position.x)) << ", " << fixed(to_double(last.position.y))
      << ") turned " << fixed(last.theta * 180 / M_PI) << " deg\n";
  }
  if (const auto& u = r.unresolved) {
    s << "  finest arc     " << fixed(u->finest_arc * 180 / M_PI) << " deg (epsilon "
      << fixed(u->finest_epsilon) << ")\n";
  }
  if (const auto& f = r.flattening) {
    s << "  flattening     curves within " << fixed(to_double(f->tolerance)) << ": ";
    if (f->carried_by == "inner") {
      s << "the inner polygons (" << f->inner_vertices << " object vertices) decided";
    } else if (f->carried_by == "outer") {
      s << "the outer polygons (" << f->outer_vertices << " object vertices) decided, the inner "
        << "ones gave " << verdict_name(f->inner);
    } else {
      s << "neither the inner nor the outer polygons decided";
    }
    s << "\n";
  }
  s << "  arcs           " << r.arcs << (r.mode == VerifyMode::Sampled ? " sample slices" : "")
    << arcs_period_words(r.symmetry) << ", disc polygons of " << r.disc_vertices << " corners\n";
  s << "  time           " << fixed(r.seconds, 3) << " s\n";
  return s.str();
}

}  // namespace cagecheck
