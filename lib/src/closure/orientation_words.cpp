// The orientations of a cage in words (the text and HTML reports).
#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/geometry/number_text.hpp>

#include <cmath>
#include <string>

namespace cagecheck {
namespace {

// Built by appending: GCC 12 warns falsely (-Wrestrict) on a literal plus a temporary string.
std::string degree_range(double min, double max) {
  std::string s(1, '[');
  s += number_text(min * 180 / M_PI);
  s += ", ";
  s += number_text(max * 180 / M_PI);
  s += ']';
  return s;
}

// "half-turn" or "quarter-turn" (symmetry 2 or 4).
std::string symmetry_words(int symmetry) {
  return symmetry == 4 ? "quarter-turn" : "half-turn";
}

}  // namespace

std::string orientations_text(const CageBounds& c, int symmetry) {
  const auto& l = c.orientations_lower;
  const bool symmetric = symmetry > 1;
  const std::string up_to = "every orientation up to its " + symmetry_words(symmetry) + " symmetry";
  if (c.full_turn) {
    if (l && l->full_turn) return "the object can turn a full circle";
    std::string s = "the object may turn a full circle";
    if (l && symmetric && l->full_period) {
      s += " (it reaches " + up_to + ", and turns at least within " + degree_range(l->min, l->max) +
           " deg)";
    } else if (l) {
      s += " (and can turn at least within " + degree_range(l->min, l->max) + " deg)";
    }
    return s;
  }
  std::string s =
      "within " + degree_range(c.orientation_min, c.orientation_max) + " deg of the file's pose";
  // A reach of the whole period places the object's occupied set every way, while the object
  // itself turns only so far (a robot in one of two holes must stay in it).
  if (symmetric && c.full_period) s = up_to + "; the object itself turns " + s;
  if (l) {
    s += " (and reaches at least " + degree_range(l->min, l->max) +
         (symmetric && l->full_period && !c.full_period ? ", " + up_to : "") + ")";
  }
  return s;
}

}  // namespace cagecheck
