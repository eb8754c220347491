// The arcs that cover the circle of orientations (docs/theory.md, "Over every orientation"):
// each with its exact sample rotation and the epsilon that bounds how far any body point moves
// between the sample and any angle of the arc (the Lemma), kept in angular order with the start
// slice (theta = 0 exactly, epsilon 0) as arc 0 beside them.
#pragma once

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/geometry/rotation.hpp>

#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace cagecheck::detail {

/// An upper bound of 2 pi: arcs cover [0, kTwoPiUp], which covers the circle (or [0, kTwoPiUp /
/// k] for an object symmetric under a turn by 2 pi / k: docs/theory.md, "Symmetric objects").
extern const double kTwoPiUp;

/// An arc [lo, hi] with its exact sample, or the start slice (lo = hi = 0, epsilon 0).
struct Arc {
  double lo = 0;
  double hi = 0;
  int level = 0;  ///< arcs of one level share their width and epsilon, hence their robot shapes
  ExactRotation sample;
  Rational epsilon{0};
  /// An exact rotation whose angle is at least every angle between the sample and the arc's
  /// orientations (the outer model's rotation cores, docs/theory.md "Rotation cores"); none for
  /// the start slice and for arcs too wide for a core.
  std::optional<ExactRotation> spread;
};

/// Arc ids are stable: an arc split is replaced by two new ids; id 0 is the start slice.
class ArcPartition {
 public:
  /// `rho`: a rational upper bound of the object's radius about its reference point (with the
  /// planner's slack); `initial_arcs` sets the width of level 0, 2 pi / initial_arcs;
  /// `symmetry` k (1, 2 or 4): the object turned by 2 pi / k is itself, and the arcs cover one
  /// period [0, 2 pi / k], whose end is the start orientation again (symmetry_order,
  /// object_symmetry.hpp): initial_arcs / k arcs of that width (at least four).
  ArcPartition(const Rational& rho, int initial_arcs, int symmetry = 1);

  /// The first partition: the arcs of level 0 over one period; then, with `start` arcs
  /// ([lo, hi] in radians; those beyond the period ignored), every arc split while a start arc
  /// it overlaps is narrower than three quarters of it, as long as the arcs stay within
  /// `max_arcs` (VerifyOptions::start_arcs).
  void cover_circle(const std::vector<std::pair<double, double>>& start = {},
                    std::size_t max_arcs = 0);
  /// k: the arcs cover [0, period_up()], a double just above 2 pi / k.
  int symmetry() const { return symmetry_; }
  /// How many arcs of level 0 cover the period.
  std::size_t first_arcs() const { return static_cast<std::size_t>(initial_arcs_); }
  double period_up() const { return kTwoPiUp / symmetry_; }
  /// A double just below 2 pi / k.
  double period_down() const { return 2 * M_PI / symmetry_; }
  /// Halves each arc of `arcs` (their ids are retired; their halves get new ids).
  void split(const std::set<std::size_t>& arcs);

  const Arc& arc(std::size_t id) const { return arcs_[id]; }
  /// The current arcs (without the start slice), by angle.
  const std::vector<std::size_t>& order() const { return order_; }
  std::size_t size() const { return order_.size(); }
  /// Where current arc `id` stands in `order()`.
  std::size_t position(std::size_t id) const { return position_.at(id); }
  /// The arcs beside `id`: its two neighbours, and the start slice for the first and last arcs
  /// (the start slice's neighbours are the first and last arcs).
  std::vector<std::size_t> neighbours(std::size_t id) const;

  /// The run of `reached` arcs about theta = 0 (a motion from the start turns continuously, and
  /// the graphs' links join neighbours only, so what it reaches is one such run): `forward` arcs
  /// of `order()` from the first on, `backward` from the last down (none counted twice); `full`
  /// when every arc is reached.
  struct ReachedRun {
    std::size_t forward = 0, backward = 0;
    bool full = false;
  };
  ReachedRun reached_run(const std::set<std::size_t>& reached) const;

  /// Every current arc as the report shows it, over the whole circle: for a symmetric object
  /// each arc once per period, turned, and reached where `reached` holds (arc, copy), copy the
  /// period it is turned by (0 for an object without symmetry; lifted_reach.hpp's
  /// reached_copies: the copies a motion from the start can turn it to).
  std::vector<ArcSpan> spans(const std::set<std::pair<std::size_t, int>>& reached,
                             const std::set<std::size_t>& unresolved = {}) const;
  /// The total width of `arcs` (radians; the start slice counts nothing).
  double width(const std::set<std::size_t>& arcs) const;
  /// The finest arc's width and epsilon (what an undecided run reports).
  Unresolved finest() const;

 private:
  std::size_t add_arc(double lo, double hi, int level);
  void index_positions();

  Rational rho_;
  int initial_arcs_;
  int symmetry_;
  std::deque<Arc> arcs_;
  std::vector<std::size_t> order_;
  std::map<std::size_t, std::size_t> position_;
};

}  // namespace cagecheck::detail
