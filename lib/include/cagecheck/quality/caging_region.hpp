// Where one robot may stand, the others fixed, for the object to stay caged: a certified caging
// region (docs/theory.md, "Caging region of one robot"). The plane about the object is cut into
// cells by a quadtree that splits only cells proven neither way; each cell is proven as a whole.
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/decentralized.hpp>

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// An axis-aligned rectangle [x0, x1] x [y0, y1] (exact).
struct RegionBox {
  Rational x0, y0, x1, y1;
};

struct RegionOptions {
  std::size_t robot = 0;  ///< robot K, by its index in the scene
  /// The part of the plane cut into cells; empty: the square about the reference point outside
  /// which every placement answers as the scene without robot K (RegionReport::outside).
  std::optional<RegionBox> box;
  /// A cell whose sides are at most this long is not split again (undecided when unproven);
  /// empty: 1% of the object's diameter (the largest distance between two of its vertices,
  /// bounded from above).
  std::optional<Rational> resolution;
  /// Each verify's limits: 20 s and kRepeatedVerifyMaxArcs, the proof's own bounds.
  VerifyOptions verify = [] {
    VerifyOptions o;
    o.time_limit = 20;
    o.max_arcs = kRepeatedVerifyMaxArcs;
    return o;
  }();
  double time_budget = 600.0;  ///< seconds for the whole region; the cells left are undecided
  /// Also the paper's decentralized test on the same map (RegionReport::decentral).
  std::optional<DecentralOptions> decentral;
};

/// An undecided cell's reason where its placements straddle overlapping the object.
inline constexpr const char* kStraddlingReason =
    "at the resolution: its placements lie on both sides of overlapping the object";

/// An undecided cell's reason, and the report's note, where the time budget ran out before it.
inline constexpr const char* kBudgetReason = "the time budget";
inline constexpr const char* kBudgetNote =
    "the time budget ended the search; the cells left are undecided";

/// What every placement in a cell does.
enum class RegionClass { Caged, Escapes, Overlaps, Undecided };
const char* region_class_name(RegionClass c);  ///< "caged", "escapes", "overlaps", "undecided"

struct RegionCell {
  RegionBox box;
  RegionClass kind = RegionClass::Undecided;
  /// undecided: why (kStraddlingReason, "at the resolution: neither proof (...)", "the time
  /// budget"); empty otherwise.
  std::string reason;
};

/// The paper's decentralized neighbour-pair test on a region's map: the team's answer with robot
/// K at each cell's centre, and where it disagrees with the cell's proven class. A measure of the
/// test, not a proof: it is a claim at one point of each cell, weighted by the cell's area.
struct DecentralMap {
  DecentralOptions options;
  /// The test's assumptions hold with robot K at its place in the file (where they do not, its
  /// answers claim nothing; the map is drawn all the same).
  bool preconditions_met = false;
  std::vector<bool> closed;  ///< per cell of the report, in its order
  double closed_area = 0;
  double false_closure_area = 0;   ///< closed where the cell is proven to escape
  double missed_closure_area = 0;  ///< open where the cell is proven caged
};

struct RegionReport {
  std::size_t robot = 0;
  RegionBox box;
  Rational resolution;
  /// The cells, disjoint but for their sides, covering the box.
  std::vector<RegionCell> cells;
  /// The scene without robot K: every placement outside the default box answers as it does
  /// (caged, escapes; undecided says nothing). With a box given, what holds outside the default
  /// box, not necessarily outside this one.
  Verdict without = Verdict::Undecided;
  RegionBox default_box;  ///< the square about the reference point beyond which `without` holds
  int verifies = 0;
  double seconds = 0.0;
  std::string note;                       ///< what limited the search, if anything
  std::optional<DecentralMap> decentral;  ///< when RegionOptions::decentral asks for it

  /// The area of the cells of `kind` (floating point, for reading).
  double area(RegionClass kind) const;
  /// The cells of `kind` merged into polygons (exact): outer rings counter-clockwise, holes
  /// clockwise; parts that touch at a corner only are separate polygons.
  std::vector<PolygonWithHoles> merged(RegionClass kind) const;
  /// The cells where the decentralized map says `closed`, or disagrees: "closed",
  /// "false-closure", "missed-closure", merged (empty without the map).
  std::vector<PolygonWithHoles> merged_decentral(const std::string& which) const;
  /// The mean width of the band where neither proof held (the undecided cells but those that
  /// straddle the object's outline): twice its area over its boundary's length (0 when none).
  double undecided_width() const;
  /// The area of the undecided cells at the resolution whose placements straddle overlapping the
  /// object (some do, some not: no finer cell can be all one, whatever the resolution).
  double straddling_area() const;
};

/// A box as `--box` writes it: "x0,y0,x1,y1", four exact numbers with x0 < x1 and y0 < y1; empty,
/// with `problem` saying why, when the text is not one.
std::optional<RegionBox> parse_region_box(const std::string& text, std::string& problem);

/// Robot K's caging region. Throws std::invalid_argument for a robot index out of range, a box
/// without area or a resolution that is not positive.
RegionReport caging_region(const Scene& scene, const RegionOptions& options = {});

/// One cell to classify, with the escapes to try first (the scene's own without robot K, a larger
/// cell's about it): each is validated against the cell's grown disc before it counts.
struct RegionCellTask {
  RegionBox box;
  std::vector<EscapeWitness> hints;
};

/// What one cell is, decided on its own — the same whoever decides it, so that `--jobs` and a
/// cluster can hand cells to workers: settled (`kind`, `reason`), or to be split, its children
/// to try `hint` first.
struct RegionCellOutcome {
  bool split = false;
  RegionClass kind = RegionClass::Undecided;
  std::string reason;
  std::optional<EscapeWitness> hint;
  int verifies = 0;
};

/// A cell left undecided because the region's time budget was spent (kBudgetReason, no verify):
/// what RegionRun::classify and the cluster's workers answer once it is.
RegionCellOutcome region_budget_outcome();

/// Decides one cell of robot `options.robot`'s region on its own: `resolution` is the run's,
/// `without` the verdict of the scene without the robot (RegionRun has both). Deterministic:
/// the same task gives the same outcome anywhere (but for verifies ended by their time limit).
RegionCellOutcome classify_region_cell(const Scene& scene, const RegionOptions& options,
                                       const Rational& resolution, Verdict without,
                                       const RegionCellTask& task);

/// The region computed a level of the quadtree at a time: `caging_region` is this run with every
/// task classified in order; a run over worker processes classifies a level's tasks anywhere and
/// records their outcomes in the tasks' order, which gives the same report.
class RegionRun {
 public:
  /// Checks the options (std::invalid_argument as caging_region) and verifies the scene without
  /// robot K.
  RegionRun(const Scene& scene, const RegionOptions& options);

  /// The cells of the next level to classify (empty when every cell is settled); the same tasks
  /// must come back to record() in this order.
  std::vector<RegionCellTask> next_level();
  /// Decides one task (classify_region_cell with this run's scene, options, resolution and
  /// verdict without robot K); once the time budget is spent, undecided with kBudgetReason (no
  /// verify), which record() notes in the report.
  RegionCellOutcome classify(const RegionCellTask& task) const;
  const Rational& resolution() const { return report_.resolution; }
  Verdict without() const { return report_.without; }
  void record(const RegionCellTask& task, const RegionCellOutcome& outcome);
  /// The tasks of a level not classified (the time budget, Ctrl-C): settled undecided.
  void give_up(const std::vector<RegionCellTask>& tasks, const std::string& reason);
  /// The budget spent, or the call stopped.
  bool out_of_time() const;
  /// The report (with the decentralized map when asked for).
  RegionReport finish();

 private:
  const Scene& scene_;
  RegionOptions options_;
  std::chrono::steady_clock::time_point started_;
  std::optional<EscapeWitness> without_escape_;
  std::vector<RegionCellTask> pending_;
  RegionReport report_;
};

/// The scene with robot `robot`'s disc replaced by the disc of `radius` about `center` (dropped
/// when `radius` is at most 0).
Scene with_robot_at(const Scene& scene, std::size_t robot, const Point2& center,
                    const Rational& radius);

}  // namespace cagecheck
