// Slice reports: JSON for programs (keys documented in docs/cli.md), text for people.
#include <cagecheck/io/slice_report.hpp>

#include <cagecheck/geometry/number_text.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace cagecheck {
namespace {

using nlohmann::json;

const char* word(Knowledge k) {
  switch (k) {
    case Knowledge::Yes:
      return "yes";
    case Knowledge::No:
      return "no";
    case Knowledge::Unknown:
      return "unknown";
  }
  return "unknown";
}

// Bounds on a component measure of the exact slice, from its inner and outer polygonal bounds.
// An empty optional stands for infinity.
struct Interval {
  std::optional<Rational> lower;  // empty: infinite (the exact component is unbounded)
  std::optional<Rational> upper;  // empty: infinite or unknown
};

// The inner bound's value is a lower bound (0 when its start is not free), the outer bound's an
// upper bound (empty when unbounded).
Interval bounds_of(const SliceReport& r, std::optional<Rational> FreeComponent::*measure) {
  const FreeComponent& in = r.inner.component;
  return Interval{in.start_free ? in.*measure : std::optional<Rational>(Rational(0)),
                  r.outer.component.*measure};
}

json optional_number(const std::optional<Rational>& v, bool take_root) {
  if (!v) return nullptr;
  const double d = to_double(*v);
  return take_root ? std::sqrt(d) : d;
}

json exact_or_null(const std::optional<Rational>& v) {
  return v ? json(to_string(*v)) : json(nullptr);
}

json component_json(const SliceBound& b) {
  const FreeComponent& c = b.component;
  return json{{"disc_polygon", b.disc == DiscBound::Inscribed ? "inscribed" : "circumscribed"},
              {"disc_vertices", b.disc_vertices},
              {"start_free", c.start_free},
              {"bounded", c.bounded},
              {"isolated_point", c.isolated_point},
              {"reaches_threshold", c.reaches_threshold},
              {"area", exact_or_null(c.area)},
              {"farthest_squared", exact_or_null(c.farthest_squared)},
              {"arrangement",
               {{"vertices", b.arrangement_vertices},
                {"edges", b.arrangement_edges},
                {"faces", b.arrangement_faces},
                {"free_components", b.free_components}}}};
}

std::string fixed(double v, int digits = 6) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string bound_text(const std::optional<Rational>& v, bool take_root) {
  if (!v) return "inf";
  return fixed(take_root ? std::sqrt(to_double(*v)) : to_double(*v));
}

}  // namespace

std::string slice_report_json(const SliceReport& r) {
  const Interval area = bounds_of(r, &FreeComponent::area);
  const Interval dist = bounds_of(r, &FreeComponent::farthest_squared);
  json penetrates = json::array();
  for (const Penetration& p : r.penetrations) penetrates.push_back(p.element);
  json doc{{"command", "slice"},
           {"theta",
            {{"requested_radians", r.requested_radians},
             {"requested_degrees", r.requested_radians * 180.0 / M_PI},
             {"rotation", {{"cos", to_string(r.rotation.cos)}, {"sin", to_string(r.rotation.sin)}}},
             {"radians_lower", r.rotation.angle_lower},
             {"radians_upper", r.rotation.angle_upper},
             {"angle_error", r.angle_error}}},
           {"reference", {to_double(r.reference.x), to_double(r.reference.y)}},
           {"reference_exact", {to_string(r.reference.x), to_string(r.reference.y)}},
           {"threshold", r.threshold ? json(to_double(*r.threshold)) : json(nullptr)},
           {"start", r.penetrating() ? "penetrating" : "free"},
           {"penetrates", penetrates},
           {"bounded", word(r.bounded)},
           {"reaches_threshold", word(r.reaches_threshold)},
           {"area",
            {{"lower", optional_number(area.lower, false)},
             {"upper", optional_number(area.upper, false)}}},
           {"farthest",
            {{"lower", optional_number(dist.lower, true)},
             {"upper", optional_number(dist.upper, true)}}},
           {"outer", component_json(r.outer)},
           {"inner", component_json(r.inner)},
           {"refinements", r.refinements},
           {"seconds", r.seconds}};
  return doc.dump(2) + "\n";
}

std::string slice_report_text(const SliceReport& r) {
  std::ostringstream s;
  const double deg = r.requested_radians * 180.0 / M_PI;
  s << "slice at theta = " << fixed(deg, 10) << " deg\n";
  s << "  exact rotation   cos = " << to_string(r.rotation.cos)
    << ", sin = " << to_string(r.rotation.sin) << "\n";
  s << "  its angle        in [" << fixed(r.rotation.angle_lower, 17) << ", "
    << fixed(r.rotation.angle_upper, 17) << "] rad, error <= " << fixed(r.angle_error, 3)
    << " rad\n";
  s << "  reference point  (" << exact_or_number_text(r.reference.x) << ", "
    << exact_or_number_text(r.reference.y) << ")\n";
  if (r.penetrating()) {
    s << "  start            PENETRATING:";
    for (const Penetration& p : r.penetrations) s << " " << p.element;
    s << " (interiors overlap at this orientation)\n";
  } else {
    s << "  start            free\n";
  }
  s << "  component        bounded: " << word(r.bounded)
    << (r.bounded == Knowledge::Yes  ? " (proven)"
        : r.bounded == Knowledge::No ? " (proven: unbounded)"
                                     : "")
    << "\n";
  s << "  threshold        " << (r.threshold ? to_string(*r.threshold) : std::string("inf"))
    << ", reached: " << word(r.reaches_threshold) << "\n";
  if (!r.penetrating()) {
    const Interval area = bounds_of(r, &FreeComponent::area);
    const Interval dist = bounds_of(r, &FreeComponent::farthest_squared);
    s << "  area             in [" << bound_text(area.lower, false) << ", "
      << bound_text(area.upper, false) << "]\n";
    s << "  farthest reach   in [" << bound_text(dist.lower, true) << ", "
      << bound_text(dist.upper, true) << "]"
      << (r.outer.component.isolated_point ? " (the start is an isolated free point)" : "") << "\n";
  }
  s << "  disc polygons    " << r.outer.disc_vertices
    << " corners (inscribed: outer bound, circumscribed: inner bound), " << r.refinements
    << " refinement(s)\n";
  s << "  arrangements     outer " << r.outer.arrangement_faces << " faces / "
    << r.outer.arrangement_edges << " edges, inner " << r.inner.arrangement_faces << " faces / "
    << r.inner.arrangement_edges << " edges\n";
  s << "  time             " << fixed(r.seconds, 3) << " s\n";
  return s.str();
}

}  // namespace cagecheck
