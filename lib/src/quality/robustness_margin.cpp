// The robustness margin of a cage (docs/theory.md, "How good is a cage: the robustness margin"):
// a lower bound proven by certified verify on the scene with every robot shrunk (bisection), an
// upper bound by a concrete perturbation that certified verify proves escaping; per robot, the
// same with one robot; for an escape, its clearance by growing the robots.
#include <cagecheck/quality/robustness_margin.hpp>

#include <cagecheck/closure/incremental_verifier.hpp>

#include "geometry/eroded_polygon.hpp"
#include "geometry/ring_geometry.hpp"
#include "quality/perturbation_candidates.hpp"
#include "quality/tightest_pose.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

namespace cagecheck {
namespace {

using detail::Directions;

// The first robot that touches the object where the file puts it (its centre exactly its radius
// from the object's boundary), if any: grown by any amount, it overlaps the object, whose
// interior comes arbitrarily near every boundary point.
std::optional<std::size_t> touching_robot(const Scene& scene) {
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const Robot& r = scene.robots[i];
    if (geom::squared_distance_to_boundary(r.center, r.center, scene.object) <= r.radius * r.radius)
      return i;
  }
  return std::nullopt;
}

// The width and height of the bounding box of `ring`'s vertices.
std::pair<Rational, Rational> extent(const Ring& ring) {
  const geom::BoundingBox b = geom::bounding_box(ring);
  return {b.width(), b.height()};
}

// Half the smaller side of the obstacle's bounding box: eroded by more, nothing is left of it.
Rational obstacle_reach(const Obstacle& o) {
  const auto [w, h] = extent(o.vertices);
  return std::min(w, h) / 2;
}

// A bracket of bisection: `lo` proven (by `proof`), `hi` not; `failure` is verify's answer at
// the smallest `hi` tried, if one was.
struct ShrinkBracket {
  Rational lo, hi;
  VerifyReport proof;
  std::optional<VerifyReport> failure;
  Rational failure_at{0};
  std::optional<Rational> escaped_at;   ///< the smallest shrink proven escaping, if any was
  std::optional<EscapeWitness> escape;  ///< its escape
  /// `escape` is an earlier probe's escape followed again (IncrementalVerifier), pushed away from
  /// the robots: where it passes them says less about which way they must move than
  /// `found_escape`, the escape at the smallest shrink that verify found itself.
  bool escape_followed = false;
  std::optional<EscapeWitness> found_escape;
};

class MarginSearch {
 public:
  MarginSearch(const Scene& scene, const MarginOptions& options)
      : scene_(scene),
        options_(options),
        verifier_(options.verify),
        started_(std::chrono::steady_clock::now()) {}

  MarginReport run() {
    const VerifyReport start = check(scene_);
    report_.verdict = start.verdict;
    report_.obstacles = options_.obstacles;
    if (start.verdict == Verdict::Escapes && start.witness) {
      report_.note = "the object escapes: there is no cage to measure";
      escape_clearance(*start.witness);
      return finish();
    }
    if (!proves_closure(start.verdict)) {
      report_.note = "the scene itself is not proven caged (" +
                     std::string(verdict_name(start.verdict)) + "): no lower bound";
      return finish();
    }
    common_margin(start);
    if (options_.per_robot) {
      for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
        std::optional<Breaking> alone;
        report_.robots.push_back(robot_margin(i, alone));
        if (alone) adopt_robot_breaking(i, std::move(*alone));
      }
    }
    return finish();
  }

 private:
  // A perturbation proven to break the cage.
  struct Breaking {
    Rational delta;
    Scene scene;
    EscapeWitness witness;
  };

  VerifyReport check(const Scene& s) {
    ++report_.verifies;
    return verifier_.verify(s);
  }

  // The budget spent, or the call stopped (VerifyOptions::stop: every verify would end at once).
  bool out_of_time() const {
    if (stop_requested(options_.verify)) return true;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
           options_.time_budget;
  }

  // The bracket [lo, hi] is within the tolerance, relative to hi.
  bool narrow(const Rational& lo, const Rational& hi) const {
    return hi <= 0 || to_double((hi - lo) / hi) <= options_.tolerance;
  }

  Rational largest_radius() const {
    Rational largest = 0;
    for (const Robot& r : scene_.robots) largest = std::max(largest, r.radius);
    return largest;
  }

  // The shrink beyond which nothing changes: every robot dropped (and every obstacle eroded
  // away when they shrink too).
  Rational largest_shrink() const {
    Rational largest = largest_radius();
    if (options_.obstacles) {
      for (const Obstacle& o : scene_.obstacles) largest = std::max(largest, obstacle_reach(o));
    }
    return largest;
  }

  // A robot's own breaking perturbation (it alone moved, the others in place) moves every robot
  // by at most its size, so it bounds the common margin too: the common upper bound is the
  // smallest any search found, and a note written for a larger one (or for none) goes.
  void adopt_robot_breaking(std::size_t i, Breaking found) {
    if (report_.upper && *report_.upper <= found.delta) return;
    report_.upper = found.delta;
    report_.breaking = std::move(found.scene);
    report_.witness = std::move(found.witness);
    if (note_from_upper_) {
      report_.note.clear();
      note_from_upper_ = false;
      note_radius_cap(failed_at_);
    }
    report_.upper_robot = i;
  }

  MarginReport finish() {
    report_.verifies_from_earlier_arcs = verifier_.started_from_earlier_arcs();
    report_.verifies_from_earlier_escapes = verifier_.earlier_escapes_reused();
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    return report_;
  }

  // Bisection of the shrink `what` between `lo` (proven by `proof`) and `hi` (not proven, or
  // not tried yet: then tried first).
  ShrinkBracket bisect(const Shrink& what, const Rational& lo, const Rational& hi,
                       const VerifyReport& proof) {
    ShrinkBracket b{lo,           hi,           proof, std::nullopt, Rational(0),
                    std::nullopt, std::nullopt, false, std::nullopt};
    double estimate = -1;  // of the critical shrink, from the last escape's clearance (-1: none)
    bool hinted = false;
    bool pinned = false;
    for (int step = 0; step < options_.steps && !narrow(b.lo, b.hi); ++step) {
      if (out_of_time()) {
        report_.note = "the time budget ended a bisection after " + std::to_string(step) + " steps";
        break;
      }
      // The hint is taken once: where it is off (an escape past one robot of several shrunk,
      // or not the tightest escape) it would only creep down from above. When the hinted
      // probe's own escape puts the critical shrink within the tolerance below it, the critical
      // shrink is pinned: the next probe goes straight to just inside the tolerance (once; a
      // probe above the critical shrink escapes cheaply, and bisection goes on from there).
      const bool pin = hinted && !pinned && estimate >= 0 &&
                       estimate >= to_double(b.hi) * (1 - options_.tolerance);
      const Rational mid = next_probe(b, hinted ? -1 : estimate, pin);
      pinned = pinned || pin;
      hinted = hinted || estimate >= 0;
      estimate = -1;
      const int reused = verifier_.earlier_escapes_reused();
      VerifyReport r = check(shrunk_scene(scene_, mid, what));
      const bool followed = verifier_.earlier_escapes_reused() > reused;
      if (r.verdict == Verdict::Escapes && r.witness && !followed) b.found_escape = r.witness;
      if (proves_closure(r.verdict)) {
        b.lo = mid;
        b.proof = std::move(r);
      } else {
        b.hi = mid;
        if (r.verdict == Verdict::Escapes) {
          b.escaped_at = mid;
          b.escape = r.witness;
          b.escape_followed = followed;
          if (r.witness) {
            const Scene failed = shrunk_scene(scene_, mid, what);
            if (!failed.robots.empty())
              estimate = to_double(mid) - detail::tightest_pose(failed, *r.witness).clearance;
          }
        }
        b.failure = std::move(r);
        b.failure_at = mid;
      }
    }
    return b;
  }

  // The next shrink to try in (lo, hi). A verify costs the more the nearer its shrink is to the
  // critical one from below (docs/benchmarks.md), so the probes are placed, not halved, once
  // there is a hint: just above the critical shrink an escape's clearance suggests (the same
  // escape still gets through with every robot grown by less than its clearance, so the
  // critical shrink is at most about the escape's shrink minus its clearance; a cheap escape
  // there brings hi down), and, with the bracket within three tolerances, just inside the
  // tolerance below hi (a cage there ends the search), or there at once when `pin`. `estimate` <
  // 0: no hint. Otherwise, and whenever a placed probe would not fall strictly inside, the
  // middle. Only where verify is asked changes: each bound
  // is still a verified cage or escape.
  Rational next_probe(const ShrinkBracket& b, double estimate, bool pin) const {
    const double lo = to_double(b.lo), hi = to_double(b.hi), tol = options_.tolerance;
    std::optional<double> want;
    if (estimate > lo && estimate < hi) {
      want = estimate * (1 + tol / 8);
    } else if (hi > 0 && (pin || (hi - lo) / hi <= 3 * tol)) {
      want = hi * (1 - 0.9 * tol);
    }
    if (want) {
      const mpz_class scale(1 << 24);
      Rational p(mpz_class(std::to_string(std::llround(*want * (1 << 24)))), scale);
      p.canonicalize();
      if (p > b.lo && p < b.hi) return p;
    }
    return (b.lo + b.hi) / 2;
  }

  void common_margin(const VerifyReport& start) {
    report_.lower = Rational(0);
    report_.lower_proof = start;
    const Rational largest = largest_shrink();
    if (largest == 0) return;
    const Shrink what{std::nullopt, options_.obstacles};
    if (VerifyReport all = check(shrunk_scene(scene_, largest, what));
        proves_closure(all.verdict)) {
      report_.lower = largest;
      report_.lower_proof = std::move(all);
      report_.note = options_.obstacles
                         ? "every robot may be dropped and every obstacle eroded away"
                         : "every robot may be dropped: the obstacles alone cage the object";
      return;
    }
    const ShrinkBracket b = bisect(what, Rational(0), largest, start);
    report_.lower = b.lo;
    report_.lower_proof = b.proof;
    if (b.failure && b.failure->witness) {
      const Scene failed = shrunk_scene(scene_, b.failure_at, what);
      if (!failed.robots.empty()) {
        CriticalOrientation c = detail::tightest_pose(failed, *b.failure->witness);
        c.shrink = b.failure_at;
        report_.critical = c;
      }
    }
    if (scene_.robots.empty()) {
      report_.note = "no robots to move: no breaking perturbation tried";
    } else if (report_.note.empty()) {
      // From the smallest shrink proven escaping: below it (an undecided shrink near the
      // critical margin) the perturbations of that size are near critical too, and each of
      // their verifies would spend its whole time limit.
      const Rational from = std::max(b.escaped_at.value_or(b.hi), Rational(largest / 1024));
      std::optional<Breaking> found = off_escape(b);
      if (!found || !narrow(*report_.lower, found->delta)) {
        auto searched = upper_bound(candidates(b, true), from, *report_.lower, largest_radius());
        if (!searched && !out_of_time()) {
          report_.note.clear();
          searched = upper_bound(candidates(b, false), from, *report_.lower, largest_radius());
        }
        if (searched && (!found || searched->delta < found->delta)) {
          found = std::move(searched);
        } else if (found) {
          report_.note.clear();  // "none found" speaks of the search, not of the bound held
          note_from_upper_ = false;
        }
      }
      if (found) {
        report_.upper = found->delta;
        report_.breaking = found->scene;
        report_.witness = found->witness;
      }
      failed_at_ = b.escaped_at.value_or(b.hi);
      note_radius_cap(failed_at_);
    }
  }

  // The robots at full size moved just out of the way of the escape at the smallest shrink
  // proven escaping, by what it cuts into each (with an eighth of the tolerance to spare), and
  // that escape followed again in the moved scene: a perturbation about as large as the shrink
  // itself, proven escaping by the validator alone (no slices). Empty where the moves are not
  // found, would take a robot through the object, or the escape does not pass them.
  std::optional<Breaking> off_escape(const ShrinkBracket& b) {
    if (!b.escape || !b.escaped_at || out_of_time()) return std::nullopt;
    const double target = to_double(*b.escaped_at) * options_.tolerance / 8;
    const auto moves = detail::moves_off_escape(scene_, *b.escape, target);
    if (!moves || !detail::moves_clear_of_object(scene_, moves->first, moves->second))
      return std::nullopt;
    Scene s = detail::moved(scene_, moves->first, moves->second);
    std::optional<VerifyReport> r = verifier_.earlier_escape(s);
    if (!r || !r->witness) return std::nullopt;
    ++report_.verifies;
    s.expected_verdict = "escapes";
    return Breaking{moves->second, std::move(s), std::move(*r->witness)};
  }

  // The perturbations to try: first the moves that clear the way of the escape found at the
  // smallest shrink proven escaping (it passes the shrunk robots, so the robots it would cut
  // into at full size moved out of its way by about the shrink may let it, or one near it,
  // through: the bar held by six robots, 54% wide without them), then the generic ones.
  std::vector<detail::Directions> candidates(const ShrinkBracket& b, bool first_round) {
    std::vector<detail::Directions> out;
    const std::optional<EscapeWitness> none;
    for (const auto* escape : {b.escape_followed ? &b.found_escape : &none, &b.escape}) {
      if (!*escape) continue;
      if (auto d = detail::clearing_moves(scene_, **escape)) {
        out.push_back(*d);
        clearing_tried_ = true;
      }
    }
    for (detail::Directions& d : detail::candidate_perturbations(scene_, first_round))
      out.push_back(std::move(d));
    return out;
  }

  // Where the bracket stays wide because the lower bound cannot pass a robot's radius: a robot
  // the proven cage (shrunk by the lower bound) still has, and the smallest shrink not proven
  // caged, `failed_at`, has lost (radius in (lower, failed_at]). Moving that robot by its radius
  // need not break the cage, but shrinking says nothing of such moves (docs/theory.md).
  void note_radius_cap(const Rational& failed_at) {
    if (!report_.note.empty() || !report_.upper || narrow(*report_.lower, *report_.upper)) return;
    std::optional<std::size_t> smallest;
    for (std::size_t i = 0; i < scene_.robots.size(); ++i) {
      const Rational& r = scene_.robots[i].radius;
      if (r > *report_.lower && r <= failed_at &&
          (!smallest || r < scene_.robots[*smallest].radius))
        smallest = i;
    }
    if (!smallest) return;
    // Moved by its own radius or more that robot is proven to break the cage: the note would
    // contradict the upper bound (a robot plugging a U of walls, with --per-robot).
    if (report_.upper_robot == smallest && report_.upper &&
        *report_.upper <= scene_.robots[*smallest].radius)
      return;
    std::ostringstream text;
    text << "the lower bound stays below " << to_double(scene_.robots[*smallest].radius)
         << ", the radius of robots[" << *smallest << "]: the proven cage still has it, the scene "
         << "shrunk by " << to_double(failed_at)
         << " (not proven caged) has lost it, and moving it that far need not break the cage";
    report_.note = text.str();
    note_from_upper_ = true;
  }

  // The first of `candidates[first, first + count)` that escapes at delta, if any.
  std::optional<std::pair<std::size_t, Breaking>> breaking_at(
      const std::vector<Directions>& candidates, const Rational& delta, std::size_t first = 0,
      std::size_t count = SIZE_MAX) {
    for (std::size_t c = first; c < candidates.size() && c - first < count; ++c) {
      if (out_of_time()) return std::nullopt;
      // A robot that would have to pass through the object to get there (one in its hole jumping
      // across its body) is not a perturbation anyone asks about: skipped, not verified.
      if (!detail::moves_clear_of_object(scene_, candidates[c], delta)) continue;
      Scene s = detail::moved(scene_, candidates[c], delta);
      VerifyReport r = check(s);
      if (r.verdict == Verdict::Escapes && r.witness) {
        s.expected_verdict = "escapes";  // proven: a file written from it says so, not the cage's
        return std::pair{c, Breaking{delta, std::move(s), std::move(*r.witness)}};
      }
    }
    return std::nullopt;
  }

  // How far a perturbation may move a robot of radius `radius`: twice the radius, or the
  // object's bounding box's width plus height when that is more. Small robots in a wide ring
  // hold an object long after they shrink to nothing (fig. 10: radius 0.15, gaps 0.15, a star
  // 2 across), so only moves on the object's own scale open a gap it fits through.
  Rational perturbation_reach(const Rational& radius) const {
    const auto [w, h] = extent(scene_.object.outer);
    return std::max(Rational(2 * radius), Rational(w + h));
  }

  // Perturbations of growing size from `from`, doubling up to `perturbation_reach(radius)`; the
  // first that escapes is then bisected down towards `proven` (its own directions only). The
  // common search (`common`) says in the note why it found none; one robot's search does not.
  std::optional<Breaking> upper_bound(const std::vector<Directions>& candidates,
                                      const Rational& from, const Rational& proven,
                                      const Rational& radius, bool common = true) {
    Rational below = proven;
    std::optional<std::pair<std::size_t, Breaking>> found;
    const Rational reach = perturbation_reach(radius);
    for (Rational delta = from; delta <= reach; delta *= 2) {
      if ((found = breaking_at(candidates, delta))) break;
      below = delta;
      if (out_of_time()) break;
    }
    if (!found) {
      if (common && report_.note.empty()) {
        std::ostringstream up_to;
        up_to << to_double(reach);
        note_from_upper_ = !out_of_time();
        report_.note =
            out_of_time()
                ? "the time budget ended the search for a breaking perturbation"
                : "no breaking perturbation found (robots moved up to " + up_to.str() +
                      " along straight lines clear of the object: " +
                      (clearing_tried_ ? "out of the way of the shrunk cage's escape, " : "") +
                      "neighbours apart, all outwards, the ring split in halves, or "
                      "each alone in eight directions)";
      }
      return std::nullopt;
    }
    Breaking best = std::move(found->second);
    // Until the bracket is within the tolerance, or the bisection itself is within a quarter of
    // it: then the lower bound makes the width, and each further probe near the critical
    // margin would spend its whole time limit for nothing. Where the bracket stays wide even
    // with the upper end at `below` (the lower bound held down by a robot's radius, fig. 10),
    // the upper end only needs the tolerance itself.
    const auto settled = [&] {
      const double precision = narrow(proven, below) ? options_.tolerance / 4 : options_.tolerance;
      return to_double((best.delta - below) / best.delta) <= precision;
    };
    for (int step = 0;
         step < options_.steps && !narrow(proven, best.delta) && !settled() && !out_of_time();
         ++step) {
      const Rational mid = (below + best.delta) / 2;
      if (auto closer = breaking_at(candidates, mid, found->first, 1)) {
        best = std::move(closer->second);
      } else {
        below = mid;
      }
    }
    return best;
  }

  // Robot i: the cage without it, then (when it is needed) its own margin, from the common one;
  // `breaking` receives the perturbation that gave its upper bound.
  RobotMargin robot_margin(std::size_t i, std::optional<Breaking>& breaking) {
    RobotMargin m;
    m.robot = i;
    if (out_of_time()) return m;
    const Rational radius = scene_.robots[i].radius;
    const Shrink what{i, false};
    VerifyReport without = check(shrunk_scene(scene_, radius, what));
    m.without = without.verdict;
    if (proves_closure(without.verdict)) return m;
    const ShrinkBracket b = bisect(what, *report_.lower, radius, report_.lower_proof);
    m.lower = b.lo;
    // First robot i moved out of the way of the escape with only it shrunk (the others are at
    // full size there, so it is the one robot that escape cuts into), then in the fixed
    // directions.
    std::vector<Directions> alone;
    if (b.escape) {
      if (const auto d = detail::clearing_moves(scene_, *b.escape);
          d && ((*d)[i].x != 0 || (*d)[i].y != 0)) {
        Directions only(scene_.robots.size(), Point2{Rational(0), Rational(0)});
        only[i] = (*d)[i];
        alone.push_back(only);
      }
    }
    detail::append_single_moves(alone, scene_, i);
    breaking = upper_bound(alone, std::max(b.escaped_at.value_or(b.hi), Rational(radius / 1024)),
                           b.lo, radius, false);
    if (breaking) m.upper = breaking->delta;
    return m;
  }

  // For an escape: robots grown by doubling sizes until the escape is no longer proven, then
  // bisected; the upper end only where verify proves that no escape is left.
  void escape_clearance(const EscapeWitness& own) {
    EscapeClearance c;
    c.witness = own;
    const Rational largest = largest_radius();
    if (largest == 0) {
      report_.clearance = c;
      return;
    }
    // The scene is valid (verify proved its escape), so a robot this near touches, and the
    // clearance is 0 exactly: no growth to search.
    if (const auto i = touching_robot(scene_)) {
      report_.note += "; robots[" + std::to_string(*i) +
                      "] touches the object at the start, so grown by any amount it overlaps "
                      "it: the clearance is 0";
      report_.clearance = c;
      return;
    }
    Rational hi = largest / 64;
    std::optional<Rational> failed;
    for (int doubling = 0; doubling < 40 && !out_of_time(); ++doubling, hi *= 2) {
      if (!escapes_grown(hi, c)) {
        failed = hi;
        break;
      }
    }
    if (failed) {
      for (int step = 0; step < options_.steps && !narrow(c.lower, *failed) && !out_of_time();
           ++step) {
        const Rational mid = (c.lower + *failed) / 2;
        if (!escapes_grown(mid, c)) failed = mid;
      }
    }
    report_.clearance = c;
  }

  // Whether the robots grown by `delta` still let the object escape (proven); records the
  // proof in `c`, or the proof that nothing escapes.
  bool escapes_grown(const Rational& delta, EscapeClearance& c) {
    VerifyReport r = check(grown_robots(scene_, delta));
    if (r.verdict == Verdict::Escapes && r.witness) {
      if (delta > c.lower) {
        c.lower = delta;
        c.witness = std::move(*r.witness);
      }
      return true;
    }
    const bool pinned = r.verdict == Verdict::Invalid && !r.penetrations.empty();
    if ((proves_closure(r.verdict) || pinned) && (!c.upper || delta < *c.upper)) {
      c.upper = delta;
      c.upper_verdict = r.verdict;
    }
    return false;
  }

  const Scene& scene_;
  MarginOptions options_;
  // The probes differ in their robots only: each starts from the last cage's arcs.
  IncrementalVerifier verifier_;
  std::chrono::steady_clock::time_point started_;
  MarginReport report_;
  bool clearing_tried_ = false;   // the shrunk cage's escape gave clearing moves to try
  bool note_from_upper_ = false;  // the note says why the upper bound is missing or loose
  Rational failed_at_{0};         // the smallest shrink of the common bisection not proven caged
};

}  // namespace

Scene shrunk_robots(const Scene& scene, const Rational& delta) {
  return shrunk_scene(scene, delta, Shrink{});
}

Scene shrunk_scene(const Scene& scene, const Rational& delta, const Shrink& what) {
  Scene out = scene;
  out.robots.clear();
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const Robot& r = scene.robots[i];
    if (what.only_robot && *what.only_robot != i) {
      out.robots.push_back(r);
    } else if (r.radius > delta) {
      out.robots.push_back(Robot{r.center, r.radius - delta});
    }
  }
  if (what.obstacles && delta > 0) {
    out.obstacles.clear();
    for (const Obstacle& o : scene.obstacles) {
      for (Ring& piece : detail::eroded_pieces(o.vertices, delta))
        out.obstacles.push_back(Obstacle{std::move(piece)});
    }
  }
  return out;
}

Scene grown_robots(const Scene& scene, const Rational& delta) {
  Scene out = scene;
  for (Robot& r : out.robots) r.radius += delta;
  return out;
}

MarginReport robustness_margin(const Scene& scene, const MarginOptions& options) {
  return MarginSearch(scene, options).run();
}

}  // namespace cagecheck
