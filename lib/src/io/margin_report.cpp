// margin's report (docs/cli.md). Bounds are given exactly (rational text) and as numbers; the
// JSON keys are a contract.
#include <cagecheck/io/margin_report.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace cagecheck {
namespace {

using nlohmann::json;

json bound(const std::optional<Rational>& v) {
  if (!v) return nullptr;
  return json{{"exact", to_string(*v)}, {"value", to_double(*v)}};
}

std::string number(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

std::string margin_report_json(const MarginReport& r) {
  json doc{{"verdict", verdict_name(r.verdict)},
           {"lower", bound(r.lower)},
           {"upper", bound(r.upper)},
           {"verifies", r.verifies},
           {"seconds", r.seconds}};
  if (r.lower && r.upper && *r.upper > 0)
    doc["relative_width"] = to_double((*r.upper - *r.lower) / *r.upper);
  if (!r.note.empty()) doc["note"] = r.note;
  return doc.dump(2) + "\n";
}

std::string margin_report_text(const MarginReport& r) {
  std::ostringstream s;
  s << "verdict          " << verdict_name(r.verdict) << "\n";
  if (r.lower) {
    s << "  margin at least " << number(to_double(*r.lower)) << " (exact " << to_string(*r.lower)
      << "): every robot radius reduced by it, the object is still proven caged, so robots that "
         "keep within it of their places keep the object caged\n";
  }
  if (r.upper) {
    s << "  margin at most  " << number(to_double(*r.upper)) << " (exact " << to_string(*r.upper)
      << "): robots moved by no more than it let the object escape (proven, with a validated "
         "witness)\n";
  }
  if (r.lower && r.upper && *r.upper > 0) {
    s << "  bracket width   " << number(100 * to_double((*r.upper - *r.lower) / *r.upper))
      << "% of the upper bound\n";
  }
  if (!r.note.empty()) s << "  note            " << r.note << "\n";
  s << "  verifies        " << r.verifies << " in " << number(r.seconds) << " s\n";
  return s.str();
}

}  // namespace cagecheck
