// Robot K's certified caging region (docs/theory.md, "Caging region of one robot"): a quadtree of
// cells, each proven as a whole by the scene with robot K shrunk to the disc every placement in
// it contains (caged) or grown to the disc that contains them all (escapes), where every
// placement is legal; split where neither proof holds, down to the resolution.
#include <cagecheck/quality/caging_region.hpp>

#include "geometry/exact_bounds.hpp"
#include "geometry/rectangle_union.hpp"
#include "geometry/ring_geometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cagecheck {
namespace {

Rational squared_distance(const Point2& a, const Point2& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

Rational distance_upper(const Point2& a, const Point2& b) {
  return detail::sqrt_upper(squared_distance(a, b));
}

// The square about the reference point beyond which robot K's placements answer as the scene
// without it: half-side max(M + rho, d) + rho + r (docs/theory.md).
RegionBox outside_box(const Scene& scene, std::size_t k) {
  const Point2& p0 = scene.reference;
  Rational rho = 0;
  for (const Point2& v : scene.object.outer) rho = std::max(rho, distance_upper(v, p0));
  Rational m = 0;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    if (i != k)
      m = std::max(m,
                   Rational(distance_upper(scene.robots[i].center, p0) + scene.robots[i].radius));
  }
  for (const Obstacle& o : scene.obstacles) {
    for (const Point2& v : o.vertices) m = std::max(m, distance_upper(v, p0));
  }
  const Rational d = scene.threshold.value_or(Rational(0));
  const Rational half = std::max(Rational(m + rho), d) + rho + scene.robots[k].radius;
  return RegionBox{p0.x - half, p0.y - half, p0.x + half, p0.y + half};
}

// 1% of the object's diameter, on a grid of 2^-20 of it (a limit, chosen in floating point: it
// decides no verdict).
Rational default_resolution(const Scene& scene) {
  double diameter = 0;
  const Ring& ring = scene.object.outer;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    for (std::size_t j = i + 1; j < ring.size(); ++j)
      diameter = std::max(diameter, std::sqrt(to_double(squared_distance(ring[i], ring[j]))));
  }
  const int exponent = std::ilogb(diameter * 0.01);
  const double unit = std::ldexp(1.0, exponent - 20);
  Rational r(mpz_class(std::to_string(std::llround(diameter * 0.01 / unit))), 1);
  r *= exponent - 20 >= 0 ? Rational(mpz_class(1) << (exponent - 20))
                          : Rational(mpz_class(1), mpz_class(1) << (20 - exponent));
  r.canonicalize();
  return r;
}

// What the placements of a cell are, against the object at its pose.
enum class Legality { AllOverlap, AllLegal, Mixed };

// The decentralized test with robot K at each cell's centre (one NeighbourPairTest for all: the
// object does not move), against the cells' classes.
DecentralMap decentral_map(const Scene& scene, const RegionReport& report,
                           const DecentralOptions& options) {
  DecentralMap map;
  map.options = options;
  const NeighbourPairTest test(scene, options);
  map.preconditions_met = decentralized_test(scene, test, options).preconditions_met();
  const Rational r = scene.robots[report.robot].radius;
  for (const RegionCell& c : report.cells) {
    const Point2 centre{(c.box.x0 + c.box.x1) / 2, (c.box.y0 + c.box.y1) / 2};
    const bool closed =
        decentralized_test(with_robot_at(scene, report.robot, centre, r), test, options).closed;
    map.closed.push_back(closed);
    const double area = to_double((c.box.x1 - c.box.x0) * (c.box.y1 - c.box.y0));
    if (closed) map.closed_area += area;
    if (closed && c.kind == RegionClass::Escapes) map.false_closure_area += area;
    if (!closed && c.kind == RegionClass::Caged) map.missed_closure_area += area;
  }
  return map;
}

// The exact figures of a cell: its centre, robot K's smallest and largest discs' radii.
struct CellDiscs {
  Point2 centre;
  Rational inner, outer;
  bool finest;
};

CellDiscs discs_of(const RegionBox& b, const Rational& r, const Rational& resolution) {
  const Rational w = b.x1 - b.x0, h = b.y1 - b.y0;
  const Rational half_diagonal = detail::sqrt_upper((w * w + h * h) / 4);
  return {Point2{(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2}, r - half_diagonal, r + half_diagonal,
          std::max(w, h) <= resolution};
}

// Every placement in the cell overlaps the object (its smaller disc does), or none does (its
// larger disc does not), exactly; robots may overlap obstacles and each other.
Legality legality(const Scene& scene, const CellDiscs& d) {
  const bool inside = geom::side_of_polygon(d.centre, scene.object) == geom::Side::Inside;
  const Rational d2 = geom::squared_distance_to_boundary(d.centre, d.centre, scene.object);
  if (d.inner > 0 && (inside || d2 < d.inner * d.inner)) return Legality::AllOverlap;
  if (!inside && d2 >= d.outer * d.outer) return Legality::AllLegal;
  return Legality::Mixed;
}

// `witness` is an escape of `grown` (the validator's exact check in that scene).
bool clears(const Scene& grown, const EscapeWitness& witness) {
  return validate_witness(grown, witness, grown.threshold).valid;
}

// The report's note when a limit (`reason`) left cells undecided: kBudgetNote for the budget.
std::string ended_by(const std::string& reason) {
  return reason + " ended the search; the cells left are undecided";
}

RegionCellOutcome settled(RegionClass kind, int verifies = 0, std::string reason = {}) {
  return RegionCellOutcome{false, kind, std::move(reason), std::nullopt, verifies};
}

// Neither proof held: undecided at the resolution, else split (the children try the shrunk
// scene's escape, if it found one).
RegionCellOutcome unproven(const CellDiscs& d, const VerifyReport& shrunk,
                           const VerifyReport& wide) {
  if (d.finest) {
    return settled(RegionClass::Undecided, 2,
                   std::string("at the resolution: neither proof (robot shrunk: ") +
                       verdict_name(shrunk.verdict) + ", grown: " + verdict_name(wide.verdict) +
                       ")");
  }
  return RegionCellOutcome{true, RegionClass::Undecided, {}, shrunk.witness, 2};
}

// The two proofs of a legal cell not settled otherwise: caged with robot K's smallest disc;
// escapes with its largest, along the shrunk scene's escape, then by verify.
RegionCellOutcome shrunk_then_grown(const Scene& scene, const RegionOptions& options,
                                    const CellDiscs& d, const Scene& grown) {
  const VerifyReport shrunk =
      verify(with_robot_at(scene, options.robot, d.centre, d.inner), options.verify);
  if (proves_closure(shrunk.verdict)) return settled(RegionClass::Caged, 1);
  if (shrunk.witness && clears(grown, *shrunk.witness)) return settled(RegionClass::Escapes, 1);
  const VerifyReport wide = verify(grown, options.verify);
  if (wide.verdict == Verdict::Escapes && wide.witness) return settled(RegionClass::Escapes, 2);
  return unproven(d, shrunk, wide);
}

}  // namespace

RegionRun::RegionRun(const Scene& scene, const RegionOptions& options)
    : scene_(scene), options_(options), started_(std::chrono::steady_clock::now()) {
  if (options.robot >= scene.robots.size())
    throw std::invalid_argument("region: the scene has no robots[" + std::to_string(options.robot) +
                                "] (it has " + std::to_string(scene.robots.size()) + " robots)");
  if (options.box && !(options.box->x0 < options.box->x1 && options.box->y0 < options.box->y1))
    throw std::invalid_argument("region: the box must have x0 < x1 and y0 < y1");
  if (options.resolution && *options.resolution <= 0)
    throw std::invalid_argument("region: the resolution must be positive");
  report_.robot = options.robot;
  report_.default_box = outside_box(scene, options.robot);
  report_.box = options.box.value_or(report_.default_box);
  report_.resolution = options.resolution.value_or(default_resolution(scene));
  ++report_.verifies;
  const VerifyReport without =
      verify(with_robot_at(scene, options.robot, {}, Rational(0)), options.verify);
  report_.without = without.verdict;
  if (without.verdict == Verdict::Escapes) without_escape_ = without.witness;
  RegionCellTask first{report_.box, {}};
  if (without_escape_) first.hints.push_back(*without_escape_);
  pending_.push_back(std::move(first));
}

std::vector<RegionCellTask> RegionRun::next_level() {
  return std::exchange(pending_, {});
}

RegionCellOutcome region_budget_outcome() {
  return settled(RegionClass::Undecided, 0, kBudgetReason);
}

RegionCellOutcome RegionRun::classify(const RegionCellTask& task) const {
  // Checked per cell, also in a worker process (the clock is the machine's, shared by the
  // processes forked from the run), so that a level of many slow cells cannot overrun the budget.
  if (out_of_time()) return region_budget_outcome();
  return classify_region_cell(scene_, options_, report_.resolution, report_.without, task);
}

RegionCellOutcome classify_region_cell(const Scene& scene, const RegionOptions& options,
                                       const Rational& resolution, Verdict without,
                                       const RegionCellTask& task) {
  const CellDiscs d = discs_of(task.box, scene.robots[options.robot].radius, resolution);
  const Legality legal = legality(scene, d);
  if (legal == Legality::AllOverlap) return settled(RegionClass::Overlaps);
  if (legal == Legality::Mixed) {
    if (d.finest) return settled(RegionClass::Undecided, 0, kStraddlingReason);
    return RegionCellOutcome{true, RegionClass::Undecided, {}, std::nullopt, 0};
  }
  // Caged: without robot K already, so with any disc of it.
  if (proves_closure(without)) return settled(RegionClass::Caged);
  // Escapes along an escape already found — the scene's without robot K, or one of a larger
  // cell about this one — when it clears robot K's largest disc here (validated exactly): no
  // verify. Far from the object, most cells are settled so.
  const Scene grown = with_robot_at(scene, options.robot, d.centre, d.outer);
  for (const EscapeWitness& w : task.hints) {
    if (clears(grown, w)) return settled(RegionClass::Escapes);
  }
  return shrunk_then_grown(scene, options, d, grown);
}

void RegionRun::record(const RegionCellTask& task, const RegionCellOutcome& outcome) {
  report_.verifies += outcome.verifies;
  if (!outcome.split) {
    report_.cells.push_back(RegionCell{task.box, outcome.kind, outcome.reason});
    if (outcome.reason == kBudgetReason) report_.note = ended_by(kBudgetReason);
    return;
  }
  // The children try the scene's own escape, then the escape found here (or the parent's).
  std::vector<EscapeWitness> hints;
  if (without_escape_) hints.push_back(*without_escape_);
  if (outcome.hint) {
    hints.push_back(*outcome.hint);
  } else if (task.hints.size() > (without_escape_ ? 1u : 0u)) {
    hints.push_back(task.hints.back());
  }
  const RegionBox& b = task.box;
  const Rational mx = (b.x0 + b.x1) / 2, my = (b.y0 + b.y1) / 2;
  for (const RegionBox& q : {RegionBox{b.x0, b.y0, mx, my}, RegionBox{mx, b.y0, b.x1, my},
                             RegionBox{b.x0, my, mx, b.y1}, RegionBox{mx, my, b.x1, b.y1}})
    pending_.push_back(RegionCellTask{q, hints});
}

void RegionRun::give_up(const std::vector<RegionCellTask>& tasks, const std::string& reason) {
  for (const RegionCellTask& t : tasks)
    report_.cells.push_back(RegionCell{t.box, RegionClass::Undecided, reason});
  if (!tasks.empty()) report_.note = ended_by(reason);
}

bool RegionRun::out_of_time() const {
  if (stop_requested(options_.verify)) return true;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
         options_.time_budget;
}

RegionReport RegionRun::finish() {
  give_up(next_level(), kBudgetReason);
  if (options_.decentral) report_.decentral = decentral_map(scene_, report_, *options_.decentral);
  report_.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  return report_;
}

const char* region_class_name(RegionClass c) {
  switch (c) {
    case RegionClass::Caged:
      return "caged";
    case RegionClass::Escapes:
      return "escapes";
    case RegionClass::Overlaps:
      return "overlaps";
    case RegionClass::Undecided:
      return "undecided";
  }
  return "undecided";
}

double RegionReport::area(RegionClass kind) const {
  double total = 0;
  for (const RegionCell& c : cells) {
    if (c.kind == kind) total += to_double((c.box.x1 - c.box.x0) * (c.box.y1 - c.box.y0));
  }
  return total;
}

std::vector<PolygonWithHoles> RegionReport::merged(RegionClass kind) const {
  std::vector<detail::Rectangle> rectangles;
  for (const RegionCell& c : cells) {
    if (c.kind == kind) rectangles.push_back({c.box.x0, c.box.y0, c.box.x1, c.box.y1});
  }
  return detail::rectangle_union(rectangles);
}

std::vector<PolygonWithHoles> RegionReport::merged_decentral(const std::string& which) const {
  std::vector<detail::Rectangle> rectangles;
  if (!decentral) return {};
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const bool closed = decentral->closed[i];
    const RegionClass kind = cells[i].kind;
    const bool in = which == "closed"           ? closed
                    : which == "false-closure"  ? closed && kind == RegionClass::Escapes
                    : which == "missed-closure" ? !closed && kind == RegionClass::Caged
                                                : false;
    const RegionBox& b = cells[i].box;
    if (in) rectangles.push_back({b.x0, b.y0, b.x1, b.y1});
  }
  return detail::rectangle_union(rectangles);
}

double RegionReport::straddling_area() const {
  double total = 0;
  for (const RegionCell& c : cells) {
    if (c.kind == RegionClass::Undecided && c.reason == kStraddlingReason)
      total += to_double((c.box.x1 - c.box.x0) * (c.box.y1 - c.box.y0));
  }
  return total;
}

double RegionReport::undecided_width() const {
  // The band where neither proof held, without the cells that straddle the object's outline.
  std::vector<detail::Rectangle> band;
  double band_area = 0;
  for (const RegionCell& c : cells) {
    if (c.kind != RegionClass::Undecided || c.reason == kStraddlingReason) continue;
    band.push_back({c.box.x0, c.box.y0, c.box.x1, c.box.y1});
    band_area += to_double((c.box.x1 - c.box.x0) * (c.box.y1 - c.box.y0));
  }
  const double length = detail::boundary_length(detail::rectangle_union(band));
  return length > 0 ? 2 * band_area / length : 0.0;
}

Scene with_robot_at(const Scene& scene, std::size_t robot, const Point2& center,
                    const Rational& radius) {
  Scene s = scene;
  if (radius <= 0) {
    s.robots.erase(s.robots.begin() + static_cast<std::ptrdiff_t>(robot));
  } else {
    s.robots[robot] = Robot{center, radius};
  }
  s.expected_verdict.clear();
  return s;
}

std::optional<RegionBox> parse_region_box(const std::string& text, std::string& problem) {
  std::vector<Rational> v;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const ParsedNumber n = parse_exact_number(part);
    if (!n.value) {
      problem = "--box " + text + ": " + n.problem;
      return std::nullopt;
    }
    v.push_back(*n.value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4 || !(v[0] < v[2] && v[1] < v[3])) {
    problem = "--box " + text + ": expected x0,y0,x1,y1 with x0 < x1 and y0 < y1";
    return std::nullopt;
  }
  return RegionBox{v[0], v[1], v[2], v[3]};
}

RegionReport caging_region(const Scene& scene, const RegionOptions& options) {
  RegionRun run(scene, options);
  for (std::vector<RegionCellTask> level = run.next_level(); !level.empty();
       level = run.next_level()) {
    for (const RegionCellTask& task : level) run.record(task, run.classify(task));
  }
  return run.finish();
}

}  // namespace cagecheck
