#include "closure/certified_verifier.hpp"

#include "closure/contact_release.hpp"
#include "slice/cover_arrangement.hpp"
#include "closure/escape_path.hpp"
#include "geometry/exact_bounds.hpp"
#include "slice/slice_builder.hpp"
#include "closure/straight_slide.hpp"
#include "closure/turn_plan.hpp"
#include "slice/window_clip.hpp"

#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <set>

namespace cagecheck::detail {
namespace {

// An upper bound of 2 pi: arcs cover [0, kTwoPiUp], which covers the circle.
const double kTwoPiUp = std::nextafter(2 * M_PI, std::numeric_limits<double>::infinity());
// Relative and absolute slack added to the planner's epsilon so that the validator's own,
// tighter computation from the same angles never exceeds it.
const Rational kRhoSlack(1000000001, 1000000000);
constexpr double kAngleSlack = 1e-12;
// The cage window's half-width in units of how far the start's component reaches at theta = 0.
constexpr double kWindowScale = 1.5;

// kWindow: the outer model with C-obstacles clipped to a box about the start (window_clip.hpp).
enum Model { kOuter = 0, kInner = 1, kWindow = 2 };
constexpr int kModels = 3;

// One slice under one model, with its components' summaries measured from the start.
struct SliceData {
  SliceData(const std::vector<BoundarySegment>& segments, const Deadline& deadline) : arrangement(segments, deadline) {}
  CoverArrangement arrangement;
  std::vector<BoundarySegment> boundary;
  std::vector<ComponentSummary> components;
  std::vector<char> escaping;
};

// An arc [lo, hi] with its exact sample, or the start slice (lo = hi = 0, epsilon 0).
struct ArcRecord {
  double lo = 0;
  double hi = 0;
  int level = 0;  // arcs of one level share their width and epsilon, hence their robot shapes
  ExactRotation sample;
  Rational epsilon{0};
  int disc_vertices = 0;
  std::array<std::unique_ptr<SliceData>, kModels> slice;
};

struct Link {
  std::size_t from_component;
  std::size_t to_component;
  KPoint point;
};

struct Node {
  std::size_t record;
  std::size_t component;
};

struct Search {
  std::vector<Node> nodes;
  std::vector<long> parent;
  std::vector<KPoint> via;     // point shared with the parent (the start: p0)
  long escaping_node = -1;     // first node found that is unbounded or reaches the threshold
  bool start_found = false;
  int model = kOuter;
};

class Engine {
 public:
  Engine(const Scene& scene, const VerifyOptions& options, const std::optional<Rational>& threshold,
         std::chrono::steady_clock::time_point started)
      : scene_(scene), options_(options), threshold_(threshold), started_(started),
        deadline_(started, options.time_limit), builder_(scene),
        p0_(to_kernel(scene.reference)), disc_vertices_(std::max(8, options.disc_vertices)) {
    if (threshold_) threshold_squared_ = to_ft(*threshold_ * *threshold_);
    rho_planner_ = builder_.rho() * kRhoSlack;
    for (const Robot& r : scene.robots) max_radius_ = std::max(max_radius_, to_double(r.radius));
    records_.emplace_back();  // the start slice: theta = 0 exactly, epsilon = 0
  }

  VerifyReport run() {
    VerifyReport report;
    report.mode = VerifyMode::Certified;
    report.reference = scene_.reference;
    report.threshold = threshold_;
    try {
      if (auto w = straight_slide()) {
        report.disc_vertices = disc_vertices_;
        report.reason = "found without any slice: the object slides straight out at its start orientation";
        return escaped(std::move(*w), report);
      }
      // The first partition, made only now: its exact sample rotations cost more than a
      // straight slide.
      const int n = std::max(4, options_.initial_arcs);
      const std::size_t initial_arc_count = static_cast<std::size_t>(n);
      for (int k = 0; k < n; ++k) add_arc(kTwoPiUp * k / n, k + 1 == n ? kTwoPiUp : kTwoPiUp * (k + 1) / n, 0);
      for (;;) {
        report.arcs = order_.size();
        report.disc_vertices = disc_vertices_;
        index_positions();
        if (order_.size() == initial_arc_count) {
          if (auto w = turn_then_slide()) {
            report.arcs = 0;  // no arc graph was needed
            report.reason = "found without the arc graph: the object turns in place at its start, then slides "
                            "out at one exact orientation";
            return escaped(std::move(*w), report);
          }
          // The cage window's box, once, from the start slice's inner component (needed next).
          if (options_.cage_window) window_ = cage_window();
        }
        // An escape within the start slice needs no other slice: its inner component first.
        if (const auto c = slice(0, kInner).arrangement.component_at(inner_start()); c && slice(0, kInner).escaping[*c]) {
          const Search inner = search(kInner, true);
          report.arc_spans = spans({});
          return escapes(inner, report);
        }
        // Then the outer graph, which alone proves a cage: first windowed (docs/theory.md, "Cage
        // window": C-obstacles clipped to a box about the start, a cage proof when the start's
        // components stay inside it), then of whole slices. The inner graph (the other half of
        // the arrangements) only when neither proves a cage. The whole outer search stops at the
        // first escaping component it reaches (no cage this round): if the inner graph then
        // proves the escape, the rest of the outer graph is never built; otherwise it is
        // completed (slices and links are kept, so nothing is built twice) to choose the arcs
        // to refine.
        if (window_) {
          const Search boxed = search(kWindow, true);
          if (boxed.start_found && boxed.escaping_node < 0) return caged(tightened(boxed), report);
        }
        const Search first = search(kOuter, true);
        if (!first.start_found) {
          report.verdict = Verdict::Undecided;
          report.reason = "the start is an isolated free point in every slice around theta = 0";
          return report;
        }
        if (first.escaping_node < 0) return caged(tightened(first), report);
        // At the first partition the arcs are wide and the inner model's robots grown by a large
        // epsilon: the escapes its graph could show there are the easy ones that the straight
        // slide, the turn-then-slide plan and the start slice's own inner component have already
        // looked for. Searching it (for a cage, the whole inner graph reachable from the start)
        // and completing the outer graph to choose arcs cost as much as the next round, so where
        // neither outer graph proves a cage every arc is split at once (issue 7: the paper's
        // four-robot cage, star escapes needing 64 arcs). Soundness is untouched: only the order
        // of the work changes.
        if (order_.size() == initial_arc_count &&
            refine(std::set<std::size_t>(order_.begin(), order_.end())).empty()) {
          continue;
        }
        const Search inner = search(kInner, true);
        if (inner.escaping_node >= 0) {
          report.arc_spans = spans({});
          return escapes(inner, report);
        }
        const Search outer = search(kOuter, false);
        const std::string limit = refine(arcs_to_split(outer));
        if (!limit.empty()) {
          report.verdict = Verdict::Undecided;
          report.reason = limit;
          if (!inner.start_found) {
            report.start_in_contact = true;
            report.reason += "; the object touches a robot or obstacle at its pose and no translation "
                             "away from the contacts was found, so the inner bound cannot start there (a first "
                             "turn out of the contacts is tried next; contacts with obstacles are not released "
                             "by turning)";
          }
          finest(report);
          report.arc_spans = spans({}, escaping_arcs(outer));
          return report;
        }
      }
    } catch (const TimeLimitReached&) {
      report.verdict = Verdict::Undecided;
      report.reason = "time limit of " + std::to_string(options_.time_limit) + " s reached";
      report.arcs = order_.size();
      finest(report);
      report.arc_spans = spans({});
      return report;
    }
  }

 private:
  const Scene& scene_;
  VerifyOptions options_;
  std::optional<Rational> threshold_;
  std::optional<FT> threshold_squared_;
  std::chrono::steady_clock::time_point started_;
  Deadline deadline_;  // checked inside long steps too: sweeps, sums, paths, validation
  // Freeing the kept arrangements after a stop takes time too (a third of a second for 200,000
  // vertices): the deadline keeps room for it, from their size and the rate measured whenever
  // slices are freed during refinement.
  double alive_cells_ = 0;
  double teardown_seconds_per_cell_ = kFirstSecondsPerCell;  // measured below
  SliceBuilder builder_;
  KPoint p0_;
  Rational rho_planner_;
  double max_radius_ = 0;
  int disc_vertices_;
  std::deque<ArcRecord> records_;      // records_[0] is the start slice
  std::vector<std::size_t> order_;     // current arcs, by angle
  std::map<std::size_t, std::size_t> position_;
  std::map<std::tuple<std::size_t, std::size_t, int>, std::vector<Link>> links_;
  std::unique_ptr<WitnessValidator> validator_;  // built on first use, kept for every witness
  std::optional<Window> window_;                 // of the kWindow model, when it is tried
  // The inner model's start (inner_start()): p0, or a point one validated translation away from
  // contacts at the start; worked out again when the disc polygons change.
  KPoint inner_start_;
  std::optional<Point2> release_;
  int inner_start_vertices_ = -1;
  double window_half_width_ = 0;

  void check_time() const { deadline_.check(); }

  // A new arc: its sample is the exact rotation with the smallest denominator within 1/64 of its
  // width from the middle (so inside it, and delta stays near half the width), and epsilon >= rho * delta bounds how far any body point moves between
  // the sample and any angle of the arc (docs/theory.md, "Over every orientation", Lemma).
  // Epsilon is taken from a bound on delta common to the level, (1/2 + 1/64) of its nominal
  // width with slack, so that all arcs of a level model their robots with the same radii; the
  // arc's own delta is checked against it and used instead if larger.
  std::size_t add_arc(double lo, double hi, int level) {
    ArcRecord r;
    r.lo = lo;
    r.hi = hi;
    r.level = level;
    const double width = hi - lo;
    r.sample = rotation_near(lo + 0.5 * width, std::clamp(width / 64, 1e-15, 0.1));
    const double nominal = kTwoPiUp / std::max(4, options_.initial_arcs) / std::ldexp(1.0, level);
    const double level_delta = (0.5 + 1.0 / 64) * nominal * (1 + 1e-9) + kAngleSlack;
    double delta = std::max(hi - r.sample.angle_lower, r.sample.angle_upper - lo);
    delta = std::nextafter(delta + kAngleSlack, std::numeric_limits<double>::infinity());
    r.epsilon = rho_planner_ * Rational(std::max(delta, level_delta));
    records_.push_back(std::move(r));
    order_.push_back(records_.size() - 1);
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return records_[a].lo < records_[b].lo; });
    return records_.size() - 1;
  }

  void index_positions() {
    position_.clear();
    for (std::size_t i = 0; i < order_.size(); ++i) position_[order_[i]] = i;
  }

  const SliceData& slice(std::size_t record, int model) {
    ArcRecord& r = records_[record];
    if (r.disc_vertices != disc_vertices_) {
      for (auto& s : r.slice) release(s);
      r.disc_vertices = disc_vertices_;
    }
    if (!r.slice[model]) {
      check_time();
      // Robots placed with rounded vertices (rounded_shape.hpp): the exact placement's lazy
      // vertices cost a third of a cage proof, and an arc's sets need only contain (outer) or
      // lie in (inner) F(theta).
      SliceModel m{model == kInner ? DiscBound::Circumscribed : DiscBound::Inscribed, r.epsilon,
                   corners_for(r.epsilon, model), {}, true};
      if (model == kWindow) m.window = window_;
      auto data = std::make_unique<SliceData>(builder_.segments(r.sample, m, deadline_), deadline_);
      data->boundary = data->arrangement.union_boundary();
      data->components = data->arrangement.components(p0_);
      for (const ComponentSummary& c : data->components) {
        data->escaping.push_back(c.unbounded || (threshold_squared_ && c.farthest_squared > *threshold_squared_));
      }
      alive_cells_ += cells(*data);
      r.slice[model] = std::move(data);
      deadline_.set_reserve(alive_cells_ * teardown_seconds_per_cell_, teardown_seconds_per_cell_);
    }
    return *r.slice[model];
  }

  static double cells(const SliceData& s) {
    return static_cast<double>(s.arrangement.vertices() + s.arrangement.edges() + s.arrangement.faces());
  }

  // Frees a slice, measuring how long freeing takes per arrangement cell (for the reserve).
  void release(std::unique_ptr<SliceData>& s) {
    if (!s) return;
    const double n = cells(*s);
    const auto t0 = std::chrono::steady_clock::now();
    s.reset();
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    alive_cells_ -= n;
    if (n > 10000) teardown_seconds_per_cell_ = std::max(0.5 * teardown_seconds_per_cell_, 1.5 * spent / n);
    deadline_.set_reserve(alive_cells_ * teardown_seconds_per_cell_, teardown_seconds_per_cell_);
  }

  // Disc polygon corners for an arc: an inscribed (circumscribed) polygon of any size keeps the
  // outer (inner) set a superset (subset), so the count only sets how tight the models are. An
  // arc already gives away epsilon; corners beyond what keeps the polygon's own error
  // r (1 - cos(pi / m)) below epsilon / 8 for the largest modelled radius only add segments. A
  // power of two from 8 up to the current refinement's count (robot shapes are cached by it).
  int corners_for(const Rational& epsilon, int model) const {
    if (epsilon <= 0) return disc_vertices_;
    const double e = to_double(epsilon);
    const double r = model == kInner ? max_radius_ + e : max_radius_ - e;
    if (r <= 0) return disc_vertices_;  // every robot shrunk away: nothing to draw
    int m = 8;
    while (m < disc_vertices_ && r * (1 - std::cos(M_PI / m)) > e / 8) m *= 2;
    return std::min(m, disc_vertices_);
  }

  // Points shared by components of two neighbouring slices (one sweep of both boundaries).
  const std::vector<Link>& links(std::size_t a, std::size_t b, int model) {
    const auto key = std::make_tuple(a, b, model);
    if (auto it = links_.find(key); it != links_.end()) return it->second;
    const SliceData& sa = slice(a, model);
    const SliceData& sb = slice(b, model);
    check_time();
    const CoverArrangement both(sa.boundary, sb.boundary, deadline_);
    std::vector<Link> out;
    std::map<std::size_t, std::optional<std::size_t>> map_a, map_b;
    std::set<std::pair<std::size_t, std::size_t>> seen;
    for (const SharedPoint& sp : both.shared_points()) {
      auto ca = map_a.find(sp.component0);
      if (ca == map_a.end()) ca = map_a.emplace(sp.component0, sa.arrangement.component_at(sp.point)).first;
      auto cb = map_b.find(sp.component1);
      if (cb == map_b.end()) cb = map_b.emplace(sp.component1, sb.arrangement.component_at(sp.point)).first;
      if (!ca->second || !cb->second) continue;
      if (seen.insert({*ca->second, *cb->second}).second) out.push_back(Link{*ca->second, *cb->second, sp.point});
    }
    return links_.emplace(key, std::move(out)).first->second;
  }

  std::vector<std::size_t> neighbours(std::size_t record) const {
    const std::size_t n = order_.size();
    if (record == 0) return {order_.front(), order_.back()};
    const std::size_t p = position_.at(record);
    std::vector<std::size_t> out{order_[(p + n - 1) % n], order_[(p + 1) % n]};
    if (p == 0 || p + 1 == n) out.push_back(0);
    return out;
  }

  // Breadth-first search of the component graph of one model from the start's component.
  Search search(int model, bool stop_at_escape) {
    Search s;
    s.model = model;
    std::map<std::pair<std::size_t, std::size_t>, long> id;
    auto visit = [&](std::size_t record, std::size_t component, long parent, const KPoint& via) {
      if (id.count({record, component})) return;
      id[{record, component}] = static_cast<long>(s.nodes.size());
      s.nodes.push_back(Node{record, component});
      s.parent.push_back(parent);
      s.via.push_back(via);
      if (s.escaping_node < 0 && slice(record, model).escaping[component]) s.escaping_node = static_cast<long>(s.nodes.size()) - 1;
    };
    const KPoint start = model == kInner ? inner_start() : p0_;
    if (const auto c = slice(0, model).arrangement.component_at(start)) {
      visit(0, *c, -1, start);
    } else if (model != kInner) {
      // An isolated free start (a grasp at theta = 0): any motion starts by turning, inside the
      // arcs that hold theta = 0.
      for (std::size_t r : {order_.front(), order_.back()}) {
        if (const auto c2 = slice(r, model).arrangement.component_at(p0_)) visit(r, *c2, -1, p0_);
      }
    }
    s.start_found = !s.nodes.empty();
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      if (stop_at_escape && s.escaping_node >= 0) break;
      const Node n = s.nodes[i];
      for (std::size_t other : neighbours(n.record)) {
        const bool forward = n.record < other;
        const auto& ls = forward ? links(n.record, other, model) : links(other, n.record, model);
        for (const Link& l : ls) {
          const std::size_t mine = forward ? l.from_component : l.to_component;
          const std::size_t theirs = forward ? l.to_component : l.from_component;
          if (mine == n.component) visit(other, theirs, static_cast<long>(i), l.point);
        }
      }
    }
    return s;
  }

  // Where neither proof holds, the arcs that matter are those whose reached outer components
  // escape, with their neighbours (a passage to them may be what the inner graph lacks).
  std::set<std::size_t> arcs_to_split(const Search& outer) {
    std::set<std::size_t> out;
    for (const Node& n : outer.nodes) {
      if (!slice(n.record, kOuter).escaping[n.component]) continue;
      const std::vector<std::size_t> around = n.record == 0 ? neighbours(0) : std::vector<std::size_t>{n.record};
      for (std::size_t r : around) {
        out.insert(r);
        for (std::size_t m : neighbours(r)) {
          if (m != 0) out.insert(m);
        }
      }
    }
    out.erase(0);
    return out;
  }

  std::set<std::size_t> records_of(const Search& s) const {
    std::set<std::size_t> out;
    for (const Node& n : s.nodes) {
      if (n.record != 0) out.insert(n.record);
    }
    return out;
  }

  // Splits the arcs the outer graph reaches (the motion, if any, happens there) and refines the
  // disc polygons when their error would dominate epsilon. Returns the limit that stopped it.
  std::string refine(const std::set<std::size_t>& reached) {
    if (order_.size() + reached.size() > static_cast<std::size_t>(options_.max_arcs)) {
      return "arc limit of " + std::to_string(options_.max_arcs) + " reached";
    }
    double widest_split = 0;
    for (std::size_t r : reached) widest_split = std::max(widest_split, records_[r].hi - records_[r].lo);
    if (widest_split < 1e-9) return "orientation resolution limit (arcs of 1e-9 rad) reached";
    for (std::size_t r : reached) {
      const double lo = records_[r].lo;
      const double hi = records_[r].hi;
      const int level = records_[r].level + 1;
      order_.erase(std::find(order_.begin(), order_.end(), r));
      // The split arc is gone: free its slices (and, below, the links that name it).
      for (auto& s : records_[r].slice) release(s);
      const double mid = lo + 0.5 * (hi - lo);
      add_arc(lo, mid, level);
      add_arc(mid, hi, level);
    }
    for (auto it = links_.begin(); it != links_.end();) {
      if (reached.count(std::get<0>(it->first)) || reached.count(std::get<1>(it->first))) {
        it = links_.erase(it);
      } else {
        ++it;
      }
    }
    // Disc polygon error r (1 - cos(pi/m)) against the new arcs' epsilon ~ rho * width / 2.
    const double polygon_error = max_radius_ * (1 - std::cos(M_PI / disc_vertices_));
    const double eps_estimate = to_double(builder_.rho()) * 0.25 * widest_split;
    if (polygon_error > eps_estimate && disc_vertices_ * 2 <= options_.max_disc_vertices) {
      disc_vertices_ *= 2;
      links_.clear();
    }
    return {};
  }

  std::vector<ArcSpan> spans(const std::set<std::size_t>& reached,
                             const std::set<std::size_t>& unresolved = {}) const {
    std::vector<ArcSpan> out;
    out.reserve(order_.size());
    for (std::size_t r : order_) {
      out.push_back(ArcSpan{records_[r].lo, records_[r].hi, records_[r].sample, reached.count(r) > 0,
                            unresolved.count(r) > 0});
    }
    return out;
  }

  // The arcs where the outer graph's start component escapes (the start slice's own, 0, stands
  // for its neighbours): where a motion may exist that no proof has settled.
  std::set<std::size_t> escaping_arcs(const Search& outer) {
    std::set<std::size_t> out;
    for (const Node& n : outer.nodes) {
      if (!slice(n.record, kOuter).escaping[n.component]) continue;
      if (n.record != 0) {
        out.insert(n.record);
      } else {
        for (std::size_t m : neighbours(0)) out.insert(m);
      }
    }
    return out;
  }

  void finest(VerifyReport& report) const {
    double width = std::numeric_limits<double>::infinity();
    Rational eps = 0;
    for (std::size_t r : order_) {
      if (records_[r].hi - records_[r].lo < width) {
        width = records_[r].hi - records_[r].lo;
        eps = records_[r].epsilon;
      }
    }
    report.finest_arc = width;
    report.finest_epsilon = to_double(eps);
  }

  // Where the inner model starts (docs/theory.md, "Contact at the start"). Normally p0. When the
  // object touches (or nearly touches) a robot or obstacle at its pose, the inner start slice
  // covers p0 (its robots are grown, its obstacles dilated) and no escape could be proven; then a
  // short translation away from the contacts, planned in floating point, is checked exactly (the
  // validator's translation test from the file's pose) and its end must be free in the inner
  // start slice. The escape witness begins with that leg. Steps from rho/8 down to rho 2^-30, the
  // longest that works: the farther from the contact, the coarser the polygons that still free it.
  KPoint inner_start() {
    if (inner_start_vertices_ == disc_vertices_) return inner_start_;
    inner_start_vertices_ = disc_vertices_;
    inner_start_ = p0_;
    release_.reset();
    const CoverArrangement& start = slice(0, kInner).arrangement;
    if (start.component_at(p0_)) return inner_start_;
    const double rho = to_double(builder_.rho());
    const double near = 0.02 * max_radius_ + 1e-9 * (1 + rho);
    const std::vector<Vec2> directions = release_directions(scene_, near);
    constexpr std::size_t kDirections = 12;
    for (std::size_t d = 0; d < directions.size() && d < kDirections; ++d) {
      for (int k = 3; k <= 30; ++k) {
        check_time();
        const double step = std::ldexp(rho, -k);
        const Point2 p1{scene_.reference.x + Rational(step * directions[d].x),
                        scene_.reference.y + Rational(step * directions[d].y)};
        if (!start.component_at(to_kernel(p1))) continue;
        if (!witness_validator().translation_clear(identity_rotation(), scene_.reference, p1)) continue;
        release_ = p1;
        inner_start_ = to_kernel(p1);
        return inner_start_;
      }
    }
    return inner_start_;
  }

  // Caged: no outer component reached is unbounded or reaches the threshold. The arcs reached
  // bound the orientations, the components the displacement; the inner graph gives lower bounds.
  // The box of the kWindow model: about the start, wider than the start's free component at
  // theta = 0 reaches (its inner bound, already built for the start's own check) by a factor
  // and by rho / 4 for what turning may add. Only a guess: in a box too small the start's
  // component reaches its edge, the window search proves nothing, and whole slices decide.
  // Its lines are at multiples of 2^-20 (doubles, exact in interval arithmetic, so that the
  // arrangement compares points cut at the box without exact fallbacks), rounded outwards.
  std::optional<Window> cage_window() {
    const SliceData& start = slice(0, kInner);
    const auto c = start.arrangement.component_at(p0_);
    if (!c || start.components[*c].unbounded) return std::nullopt;
    const double reach = std::sqrt(CGAL::to_double(start.components[*c].farthest_squared));
    const double half = kWindowScale * reach + 0.25 * to_double(builder_.rho());
    const double x = CGAL::to_double(p0_.x()), y = CGAL::to_double(p0_.y());
    if (!(half > 0 && half < 1e6 && std::fabs(x) < 1e6 && std::fabs(y) < 1e6)) return std::nullopt;
    constexpr double kGrid = 0x1p20;
    auto down = [](double v) { return std::floor(v * kGrid) / kGrid; };
    auto up = [](double v) { return std::ceil(v * kGrid) / kGrid; };
    const Window w{KPoint(down(x - half), down(y - half)), KPoint(up(x + half), up(y + half))};
    // The box must hold the start strictly inside (rounding only widens it; checked exactly).
    if (!(w.lo.x() < p0_.x() && p0_.x() < w.hi.x() && w.lo.y() < p0_.y() && p0_.y() < w.hi.y())) return std::nullopt;
    window_half_width_ = half;
    return w;
  }

  VerifyReport caged(const Search& outer, VerifyReport report) {
    const std::set<std::size_t> reached = records_of(outer);
    report.verdict = Verdict::Caged;
    report.arcs = order_.size();
    report.disc_vertices = disc_vertices_;
    report.full_turn = reached.size() == order_.size();
    if (outer.model == kWindow) report.cage_window = window_half_width_;
    report.arc_spans = spans(reached);
    if (!report.full_turn) {
      // The reached arcs form one cyclic run holding the first and last arcs.
      const std::size_t n = order_.size();
      std::size_t e = 0;
      while (e + 1 < n && reached.count(order_[e + 1])) ++e;
      std::size_t b = n - 1;
      while (b > 0 && reached.count(order_[b - 1])) --b;
      report.orientation_max = records_[order_[e]].hi;
      report.orientation_min = std::nextafter(records_[order_[b]].lo - kTwoPiUp, -std::numeric_limits<double>::infinity());
    } else {
      report.orientation_min = -M_PI;
      report.orientation_max = M_PI;
    }
    FT far = 0;
    for (const Node& n : outer.nodes) far = std::max(far, slice(n.record, outer.model).components[n.component].farthest_squared);
    report.max_displacement_upper = upward(sqrt_upper(to_rational(far)));
    // The lower bound from the start slice's inner component alone (every point of it is reached
    // by translating at theta = 0): searching the whole inner graph would cost as much again as
    // the proof.
    FT near = 0;
    if (const auto c = slice(0, kInner).arrangement.component_at(p0_)) near = slice(0, kInner).components[*c].farthest_squared;
    report.max_displacement_lower = to_double(sqrt_lower(to_rational(near)));
    if (report.max_displacement_lower > 0) {
      report.max_displacement_lower = std::nextafter(report.max_displacement_lower, 0.0);
    }
    // An isolated start at theta = 0 means the object cannot translate there; it may still turn
    // (a disc in a square hole spins), so it is not called immobilized: only the first-order
    // test in verify() proves that.
    if (!slice(0, outer.model).arrangement.component_at(p0_)) {
      report.reason = "at its pose the object cannot translate (the start is an isolated point of the "
                      "theta = 0 slice); the orientations it can reach are bounded as reported";
    }
    return report;
  }

  // A rotation-bounded cage's orientation range is only as fine as its extreme arcs: split the
  // arcs at both ends of the reached run (and the unreached arcs beyond them) a few times. Finer
  // arcs have smaller epsilon, so their outer sets shrink and the closure proof still holds.
  Search tightened(Search outer) {
    for (int round = 0; round < 6; ++round) {
      const std::set<std::size_t> reached = records_of(outer);
      if (reached.size() == order_.size()) break;
      const std::size_t n = order_.size();
      std::set<std::size_t> ends;
      for (std::size_t i = 0; i < n; ++i) {
        const bool in = reached.count(order_[i]) > 0;
        const bool next_in = reached.count(order_[(i + 1) % n]) > 0;
        if (in != next_in) {
          ends.insert(order_[i]);
          ends.insert(order_[(i + 1) % n]);
        }
      }
      if (order_.size() + ends.size() > static_cast<std::size_t>(options_.max_arcs)) break;
      if (!refine(ends).empty()) break;
      index_positions();
      Search again = search(outer.model, false);
      if (again.escaping_node >= 0 || !again.start_found) break;  // cannot happen; keep the proof
      outer = std::move(again);
    }
    return outer;
  }

  static double upward(const Rational& x) {
    const double d = to_double(x);
    return Rational(d) >= x ? d : std::nextafter(d, std::numeric_limits<double>::infinity());
  }

  // Radius, about the start, beyond which no robot or obstacle is met even by the object
  // (reach > M + rho), and beyond the threshold: a pose this far out ends an escape witness.
  Rational escape_reach() const {
    Rational reach = builder_.rho() + 1;
    for (const Robot& r : scene_.robots) {
      const Rational dx = r.center.x - scene_.reference.x, dy = r.center.y - scene_.reference.y;
      reach = std::max(reach, Rational(sqrt_upper(dx * dx + dy * dy) + r.radius + builder_.rho() + 1));
    }
    for (const Obstacle& o : scene_.obstacles) {
      for (const Point2& p : o.vertices) {
        const Rational dx = p.x - scene_.reference.x, dy = p.y - scene_.reference.y;
        reach = std::max(reach, Rational(sqrt_upper(dx * dx + dy * dy) + builder_.rho() + 1));
      }
    }
    if (threshold_) reach = std::max(reach, Rational(*threshold_ + 1));
    return reach;
  }

  // The escape reach, and beyond every vertex of the arrangement (the slice's path planner
  // works inside a box of this half-width).
  FT far_distance(const CoverArrangement& arrangement) const {
    FT out = to_ft(escape_reach());
    for (const KPoint& v : arrangement.vertex_points()) {
      out = std::max({out, CGAL::abs(v.x() - p0_.x()) + 1, CGAL::abs(v.y() - p0_.y()) + 1});
    }
    return out;
  }

  // Runs of translations at one rotation, shortened greedily: from each waypoint, straight to the
  // farthest later waypoint of the run that the validator's translation test accepts (exact,
  // against the real robots and obstacles). The whole witness is validated afterwards anyway.
  static EscapeWitness shortened(const EscapeWitness& w, const WitnessValidator& validator) {
    EscapeWitness out;
    out.poses.push_back(w.poses.front());
    std::size_t i = 0;
    while (i + 1 < w.poses.size()) {
      if (std::isfinite(w.splits[i])) {  // a turn in place: keep it
        out.poses.push_back(w.poses[i + 1]);
        out.splits.push_back(w.splits[i]);
        ++i;
        continue;
      }
      std::size_t end = i + 1;  // the run of translation legs i .. end-1
      while (end + 1 < w.poses.size() && !std::isfinite(w.splits[end])) ++end;
      std::size_t j = end;
      while (j > i + 1 && !validator.translation_clear(w.poses[i].rotation, w.poses[i].position, w.poses[j].position)) --j;
      out.poses.push_back(w.poses[j]);
      out.splits.push_back(w.splits[i]);
      i = j;
    }
    return out;
  }

  // The escape witness along the inner graph's path, validated before it is reported.
  VerifyReport escapes(const Search& inner, VerifyReport report) {
    std::vector<long> chain;
    for (long n = inner.escaping_node; n >= 0; n = inner.parent[static_cast<std::size_t>(n)]) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    EscapeWitness w;
    w.poses.push_back(WitnessPose{scene_.reference, identity_rotation(), 0.0});
    KPoint at = p0_;
    if (release_) {  // first away from the contacts at the start (inner_start())
      w.poses.push_back(WitnessPose{*release_, identity_rotation(), 0.0});
      w.splits.push_back(std::nan(""));
      at = to_kernel(*release_);
    }
    double theta = 0;
    auto estimate = [&](std::size_t record) { return record == 0 ? 0.0 : records_[record].sample.angle_estimate(); };
    auto translate = [&](std::size_t record, std::size_t component, const KPoint& to, const FT& half) {
      const auto waypoints = path_in_component(slice(record, kInner).arrangement, component, at, to, p0_, half, deadline_);
      if (!waypoints) throw std::logic_error("no path inside an inner component");
      for (std::size_t i = 1; i < waypoints->size(); ++i) {
        w.poses.push_back(WitnessPose{to_point((*waypoints)[i]), records_[record].sample, theta});
        w.splits.push_back(std::nan(""));
      }
      at = to;
    };
    for (std::size_t j = 0; j < chain.size(); ++j) {
      const Node n = inner.nodes[static_cast<std::size_t>(chain[j])];
      if (j > 0) {
        const Node prev = inner.nodes[static_cast<std::size_t>(chain[j - 1])];
        const KPoint q = inner.via[static_cast<std::size_t>(chain[j])];
        translate(prev.record, prev.component, q, far_distance(slice(prev.record, kInner).arrangement) + 2);
        // Turn in place at q; the arcs share the boundary angle where the bound switches.
        double boundary = 0;
        if (prev.record != 0 && n.record != 0) {
          const ArcRecord& a = records_[prev.record];
          const ArcRecord& b = records_[n.record];
          boundary = a.hi == b.lo ? a.hi : (b.hi == a.lo ? b.hi : kTwoPiUp);
        }
        const double split = theta + std::remainder(boundary - estimate(prev.record), 2 * M_PI);
        theta += std::remainder(estimate(n.record) - estimate(prev.record), 2 * M_PI);
        w.poses.push_back(WitnessPose{to_point(q), records_[n.record].sample, theta});
        w.splits.push_back(split);
      }
    }
    const Node last = inner.nodes[static_cast<std::size_t>(inner.escaping_node)];
    const SliceData& final_slice = slice(last.record, kInner);
    const FT far = far_distance(final_slice.arrangement);
    const bool unbounded = final_slice.components[last.component].unbounded;
    const KPoint target = unbounded ? KPoint(p0_.x() + far, p0_.y())
                                    : final_slice.arrangement.farthest_vertex(last.component, p0_);
    translate(last.record, last.component, target, far + 2);
    const WitnessValidator& validator = witness_validator();
    w = shortened(w, validator);
    const WitnessCheck check = validator.check(w);
    if (!check.valid) {
      report.verdict = Verdict::Undecided;
      report.reason = "internal error: the escape witness failed validation (" + check.problem +
                      "); please report this scene";
      return report;
    }
    return escaped(std::move(w), report);
  }

  VerifyReport escaped(EscapeWitness w, VerifyReport report) const {
    report.verdict = Verdict::Escapes;
    report.witness = std::move(w);
    return report;
  }

  const WitnessValidator& witness_validator() {
    if (!validator_) validator_ = std::make_unique<WitnessValidator>(scene_, threshold_);
    return *validator_;
  }

  // The simplest escapes of all, tried before any slice: a straight slide at the start
  // orientation, along a direction planned in floating point and validated exactly (the witness
  // is one translation leg to beyond the escape reach). For caged scenes this costs the plan and
  // at most kSlidePlans translation tests.
  std::optional<EscapeWitness> straight_slide() {
    if (!options_.straight_slides) return std::nullopt;
    EscapeWitness start;
    start.poses.push_back(WitnessPose{scene_.reference, identity_rotation(), 0.0});
    return slid_out(start);
  }

  // `prefix` (ending at the start position, at some exact rotation) followed by one straight
  // slide at that rotation to beyond the escape reach, if a planned direction validates.
  std::optional<EscapeWitness> slid_out(const EscapeWitness& prefix) {
    constexpr int kSlidePlans = 4;
    const Rational reach = escape_reach();
    const WitnessPose& last = prefix.poses.back();
    for (const SlidePlan& plan : plan_slides(scene_, last.rotation.angle_estimate(), to_double(reach), kSlidePlans)) {
      check_time();
      // Scaled by the larger coordinate, the exact direction is at least 1 long: the end is at
      // least `reach` from the start.
      const Rational ux(plan.x), uy(plan.y);
      const Rational scale = std::max(abs(ux), abs(uy));
      const Point2 end{scene_.reference.x + reach * ux / scale, scene_.reference.y + reach * uy / scale};
      // The slide's own leg first (the cheap part; the turn before it is the same for every
      // direction), then the whole witness.
      if (!witness_validator().translation_clear(last.rotation, last.position, end)) continue;
      EscapeWitness w = prefix;
      w.poses.push_back(WitnessPose{end, last.rotation, last.theta});
      w.splits.push_back(std::nan(""));
      if (witness_validator().check(w).valid) return w;
    }
    return std::nullopt;
  }

  // The simplest escapes that need a turn, tried before any arc graph: turn in place at the
  // start to one orientation, then slide out in the exact slice there (one slice per plan instead
  // of every arc refined until the inner graph connects). The plan is floating point; the
  // witness is validated exactly (docs/theory.md, "Over every orientation": any validated witness proves an escape),
  // and a plan that fails costs only its slice. Skipped when the start slice already escapes.
  std::optional<EscapeWitness> turn_then_slide() {
    const std::vector<TurnPlan> plans = plan_turns(scene_, 3, deadline_);
    // Straight slides after each turn first: no slice at all.
    if (options_.straight_slides) {
      for (const TurnPlan& plan : plans) {
        check_time();
        if (auto slid = slid_out(turn_in_place(plan))) return slid;
      }
    }
    if (const auto c = slice(0, kInner).arrangement.component_at(p0_); !c || slice(0, kInner).escaping[*c]) return std::nullopt;
    for (const TurnPlan& plan : plans) {
      check_time();
      EscapeWitness w = turn_in_place(plan);
      const ExactRotation target = w.poses.back().rotation;
      const double previous = w.poses.back().theta;
      const CoverArrangement arrangement(
          builder_.segments(target, SliceModel{DiscBound::Circumscribed, Rational(0), disc_vertices_, {}}, deadline_), deadline_);
      const auto component = arrangement.component_at(p0_);
      if (!component) continue;
      const ComponentSummary summary = arrangement.components(p0_)[*component];
      if (!summary.unbounded && !(threshold_squared_ && summary.farthest_squared > *threshold_squared_)) continue;
      const FT far = far_distance(arrangement);
      const KPoint goal = summary.unbounded ? KPoint(p0_.x() + far, p0_.y()) : arrangement.farthest_vertex(*component, p0_);
      const auto waypoints = path_in_component(arrangement, *component, p0_, goal, p0_, far + 2, deadline_);
      if (!waypoints) continue;
      for (std::size_t i = 1; i < waypoints->size(); ++i) {
        w.poses.push_back(WitnessPose{to_point((*waypoints)[i]), target, previous});
        w.splits.push_back(std::nan(""));
      }
      w = shortened(w, witness_validator());
      if (witness_validator().check(w).valid) return w;
    }
    return std::nullopt;
  }

  // The plan's turn in place at the start as witness legs between exact rotations.
  EscapeWitness turn_in_place(const TurnPlan& plan) const {
    EscapeWitness w;
    w.poses.push_back(WitnessPose{scene_.reference, identity_rotation(), 0.0});
    double previous = 0;
    for (std::size_t k = 1; k < plan.angles.size(); ++k) {
      const ExactRotation r = rotation_near(plan.angles[k], 1e-6);
      // The label is the exact angle's estimate, unwrapped to the planned turn.
      const double estimate = r.angle_estimate();
      const double label = estimate + 2 * M_PI * std::round((plan.angles[k] - estimate) / (2 * M_PI));
      w.splits.push_back(0.5 * (previous + label));
      w.poses.push_back(WitnessPose{scene_.reference, r, label});
      previous = label;
    }
    return w;
  }
};

}  // namespace

VerifyReport verify_certified(const Scene& scene, const VerifyOptions& options,
                              const std::optional<Rational>& threshold,
                              std::chrono::steady_clock::time_point started) {
  return Engine(scene, options, threshold, started).run();
}

}  // namespace cagecheck::detail
