// region's report (docs/cli.md). The JSON keys are a contract.
#include <cagecheck/io/region_report.hpp>

#include <cagecheck/geometry/number_text.hpp>
#include <cagecheck/io/witness_file.hpp>

#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>

namespace cagecheck {
namespace {

using nlohmann::json;

constexpr RegionClass kClasses[] = {RegionClass::Caged, RegionClass::Escapes, RegionClass::Overlaps,
                                    RegionClass::Undecided};

json ring_json(const Ring& ring) {
  json out = json::array();
  for (const Point2& p : ring) out.push_back({to_double(p.x), to_double(p.y)});
  return out;
}

json polygons_json(const std::vector<PolygonWithHoles>& polygons) {
  json out = json::array();
  for (const PolygonWithHoles& p : polygons) {
    json rings = json::array({ring_json(p.outer)});
    for (const Ring& h : p.holes) rings.push_back(ring_json(h));
    out.push_back(rings);
  }
  return out;
}

json box_json(const RegionBox& b) {
  return {to_double(b.x0), to_double(b.y0), to_double(b.x1), to_double(b.y1)};
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on a literal plus a temporary string.
std::string box_text(const RegionBox& b) {
  std::string s(1, '[');
  s += exact_or_number_text(b.x0);
  s += ", ";
  s += exact_or_number_text(b.x1);
  s += "] x [";
  s += exact_or_number_text(b.y0);
  s += ", ";
  s += exact_or_number_text(b.y1);
  s += ']';
  return s;
}

// "escapes", "is caged": the verdict as a verb phrase about the object.
std::string verdict_phrase(Verdict v) {
  return v == Verdict::Escapes ? "escapes" : std::string("is ") + verdict_name(v);
}

std::size_t count(const RegionReport& r, RegionClass kind) {
  std::size_t n = 0;
  for (const RegionCell& c : r.cells) n += c.kind == kind;
  return n;
}

json region_object(const RegionReport& r) {
  json area = json::object();
  for (RegionClass k : kClasses) area[region_class_name(k)] = r.area(k);
  json region{{"robot", r.robot},
              {"box", box_json(r.box)},
              {"default_box", box_json(r.default_box)},
              {"resolution", to_double(r.resolution)},
              {"cells", r.cells.size()},
              {"area", area},
              {"undecided_width", r.undecided_width()},
              {"straddling_area", r.straddling_area()},
              {"without", verdict_name(r.without)},
              {"verifies", r.verifies},
              {"seconds", r.seconds}};
  for (RegionClass k : kClasses) region[region_class_name(k)] = polygons_json(r.merged(k));
  if (!r.note.empty()) region["note"] = r.note;
  if (const auto& d = r.decentral) {
    region["decentral"] = {
        {"variant", d->options.variant == DecentralVariant::MinWidth ? "min-width" : "sampled"},
        {"dtheta", d->options.dtheta_degrees},
        {"sampled_at", "cell centres"},
        {"preconditions_met", d->preconditions_met},
        {"closed_area", d->closed_area},
        {"false_closure_area", d->false_closure_area},
        {"missed_closure_area", d->missed_closure_area},
        {"closed", polygons_json(r.merged_decentral("closed"))},
        {"false_closure", polygons_json(r.merged_decentral("false-closure"))},
        {"missed_closure", polygons_json(r.merged_decentral("missed-closure"))}};
  }
  return region;
}

}  // namespace

std::string region_task_json(const RegionCellTask& t) {
  json hints = json::array();
  for (const EscapeWitness& w : t.hints) hints.push_back(json::parse(witness_json(w)));
  return json{
      {"box", {to_string(t.box.x0), to_string(t.box.y0), to_string(t.box.x1), to_string(t.box.y1)}},
      {"hints", hints}}
      .dump();
}

RegionCellTask region_task_from_json(const std::string& line) {
  const json j = json::parse(line);
  const auto exact = [](const json& v) {
    const ParsedNumber n = parse_exact_number(v.get<std::string>());
    if (!n.value) throw std::runtime_error("region task: " + n.problem);
    return *n.value;
  };
  RegionCellTask t{
      RegionBox{exact(j["box"][0]), exact(j["box"][1]), exact(j["box"][2]), exact(j["box"][3])},
      {}};
  for (const json& h : j["hints"]) t.hints.push_back(witness_from_json(h.dump()));
  return t;
}

std::string region_outcome_json(const RegionCellOutcome& o) {
  return json{{"split", o.split},
              {"kind", region_class_name(o.kind)},
              {"reason", o.reason},
              {"verifies", o.verifies},
              {"hint", o.hint ? json::parse(witness_json(*o.hint)) : json(nullptr)}}
      .dump();
}

RegionCellOutcome region_outcome_from_json(const std::string& line) {
  const json j = json::parse(line);
  RegionCellOutcome o;
  o.split = j.at("split").get<bool>();
  const std::string kind = j.at("kind").get<std::string>();
  for (const RegionClass k : kClasses) {
    if (kind == region_class_name(k)) o.kind = k;
  }
  o.reason = j.at("reason").get<std::string>();
  o.verifies = j.at("verifies").get<int>();
  if (!j.at("hint").is_null()) o.hint = witness_from_json(j["hint"].dump());
  return o;
}

std::string region_report_json(const RegionReport& r) {
  return json{{"region", region_object(r)}}.dump(2) + "\n";
}

std::string regions_report_json(const std::vector<RegionReport>& reports) {
  json all = json::array();
  for (const RegionReport& r : reports) all.push_back(region_object(r));
  return json{{"regions", all}}.dump(2) + "\n";
}

std::string region_report_text(const RegionReport& r, const Scene& scene) {
  std::ostringstream s;
  const Robot& robot = scene.robots[r.robot];
  s << "robot            robots[" << r.robot << "] (radius " << exact_or_number_text(robot.radius)
    << ", at (" << exact_or_number_text(robot.center.x) << ", "
    << exact_or_number_text(robot.center.y)
    << ") in the file), the others where the file puts them\n";
  s << "box              " << box_text(r.box) << "\n";
  s << "outside          without robots[" << r.robot << "] the object "
    << verdict_phrase(r.without);
  if (r.without == Verdict::Undecided) {
    s << ": nothing is known of placements beyond " << box_text(r.default_box) << "\n";
  } else {
    s << ", and " << (r.without == Verdict::Escapes ? "it escapes" : "it stays caged")
      << " with robots[" << r.robot << "] anywhere beyond " << box_text(r.default_box) << "\n";
  }
  s << "resolution       " << exact_or_number_text(r.resolution) << " (cells no smaller)\n";
  s << "cells            " << r.cells.size();
  const char* separator = " (";
  for (RegionClass k : kClasses) {
    s << separator << count(r, k) << " " << region_class_name(k);
    separator = ", ";
  }
  s << ")\n";
  for (RegionClass k : kClasses) {
    const std::string name = region_class_name(k);
    s << "  " << name << std::string(15 - name.size(), ' ') << "area " << number_text(r.area(k));
    if (k == RegionClass::Undecided && r.area(k) > 0) {
      const double straddling = r.straddling_area();
      if (straddling > 0)
        s << " (" << number_text(straddling) << " of it where the placements straddle the object's "
          << "outline: some overlap it, some not)";
      if (r.area(k) > straddling)
        s << "; where neither proof held, a band about " << number_text(r.undecided_width())
          << " wide";
    }
    s << "\n";
  }
  if (const auto& d = r.decentral) {
    s << "decentral        the paper's test ("
      << (d->options.variant == DecentralVariant::MinWidth
              ? std::string("min-width")
              : "sampled every " + number_text(d->options.dtheta_degrees) + " deg")
      << ") with robots[" << r.robot << "] at each cell's centre"
      << (d->preconditions_met ? "" : " (its assumptions fail for this scene: it claims nothing)")
      << "\n";
    s << "  closed         area " << number_text(d->closed_area) << "\n";
    s << "  false closure  area " << number_text(d->false_closure_area)
      << " (closed where every placement escapes)\n";
    s << "  missed closure area " << number_text(d->missed_closure_area)
      << " (open where every placement cages)\n";
  }
  if (!r.note.empty()) s << "  note           " << r.note << "\n";
  s << "  verifies       " << r.verifies << " in " << number_text(r.seconds, 3) << " s\n";
  return s.str();
}

}  // namespace cagecheck
