// The options of `verify` (docs/cli.md, each maps to one flag of `cagecheck verify`).
#pragma once

#include <cagecheck/closure/verdict.hpp>
#include <cagecheck/geometry/rational.hpp>

#include <atomic>
#include <optional>
#include <utility>
#include <vector>

namespace cagecheck {

/// An escape distance d: a positive rational, or infinity (the object must get arbitrarily far).
struct Threshold {
  std::optional<Rational> distance;  ///< empty: infinity
};

/// A ceiling on the object's reference point, for escape energy (docs/theory.md, "Escape
/// energy"): poses with `up . p > level` (p the reference point, world coordinates) count as
/// forbidden in every slice, so a cage proven under it bounds every motion that stays at or below
/// it. Certified mode only; it turns the straight-slide shortcuts off (they do not know it).
struct Ceiling {
  Point2 up;
  Rational level;
};

/// The arc limit per verify of the searches and batches that run it many times (margin, energy,
/// crosscheck, simulate, verify-trajectory): many of their runs end at the limit, so it stays
/// below verify's own default.
inline constexpr int kRepeatedVerifyMaxArcs = 4096;

/// Options of `verify`; each maps to one CLI flag (docs/cli.md).
struct VerifyOptions {
  VerifyMode mode = VerifyMode::Certified;
  std::optional<Threshold> threshold;  ///< overrides the scene's threshold when set
  int slices = 360;                    ///< sampled mode: number of sample orientations K
  int initial_arcs = 16;               ///< certified mode: arcs of the first partition
  int max_arcs = 16384;                ///< certified mode: refinement stops here
  /// certified mode: where the object touches a robot at its pose and no translation leaves the
  /// contacts, refinement pauses at this many arcs (at most max_arcs) to try a first turn out of
  /// the contacts (docs/theory.md, "Contact at the start"), and goes on to max_arcs when the turn
  /// proves nothing; 0: no pause, the turn is tried only once refinement has stopped.
  int contact_turn_arcs = 4096;
  double time_limit = 60.0;     ///< seconds; then `undecided` (0 or less: at once)
  int disc_vertices = 32;       ///< corners of the first disc polygons
  int max_disc_vertices = 256;  ///< the disc polygons are refined up to this many corners
  /// certified mode: first try to slide the object straight out at its start orientation (a
  /// floating-point plan, validated exactly like every witness). Off: the slices alone decide,
  /// as before this shortcut existed (for measuring it and for testing the slice search).
  bool straight_slides = true;
  /// certified mode: let a sampling planner (RRT-Connect in floating point) look for an escape
  /// before the first arcs and again, with a doubled budget, before each later round, up to a
  /// fixed total (docs/theory.md, "Sampled escapes first"); its path counts only once the
  /// validator accepts it. Off: the proof alone, as before the planner existed.
  bool sampled_escapes = true;
  /// certified mode: first try to prove a cage from C-obstacles clipped to a box about the start
  /// (everything outside it counted free: still a superset of the free space, docs/theory.md,
  /// "Over every orientation"), falling back to whole slices when the start's component reaches the
  /// box. Off: whole slices only (for measuring it and for testing).
  bool cage_window = true;
  /// certified mode: join neighbouring arcs' outer slices through the hull of each robot's two
  /// C-obstacles (when the object is convex and the scene has no obstacles: docs/theory.md,
  /// "Links through hulls") instead of overlaying both slices. Off: always the overlay (for
  /// measuring it and for testing).
  bool hull_links = true;
  /// certified mode: after each refinement, free the arrangements of the slices whose links to
  /// both neighbouring arcs are known, keeping their components' summaries (a split beside them
  /// rebuilds them, identically). Off: every slice is kept until its arc is split (for measuring
  /// memory and for testing that the verdicts and figures do not change).
  bool drop_settled_slices = true;
  /// certified mode: for an object that a half or quarter turn about its reference point maps
  /// onto itself exactly, cover only that turn with arcs: the placements at theta and at theta
  /// plus the turn are the same set, so the free space repeats (docs/theory.md, "Symmetric
  /// objects"). A ceiling bounds the reference point, which turning does not move, so it keeps
  /// the period (`cagecheck energy` puts the reference point at the centre of mass). Off: the
  /// whole circle (for measuring it and for testing).
  bool symmetry = true;
  /// certified mode, caged: after the proof, refine the arcs until the displacement bounds and
  /// the orientation range's bounds (the inner graph's reach against the outer graph's) are each
  /// within this fraction of their upper end, or a limit (time, arcs) ends it, keeping the
  /// tightest bounds proven (docs/theory.md, "Bounds of a cage"). 1: the bounds the proof left,
  /// no work after it (the library's default, for the tools that call verify many times);
  /// `cagecheck verify` and `report` default to 0.05.
  double bounds_tolerance = 1.0;
  /// certified mode: processes one verify runs on (this one and `jobs - 1` forked copies, each
  /// building the slices and links of a run of arcs before a search of the graph; docs/theory.md,
  /// "Links on several processes"). The verdict, bounds and witness are the same for every
  /// count. 1: this process alone. A caller with threads of its own should keep 1 (a fork copies
  /// only the calling thread).
  int jobs = 1;
  /// No CLI flag: a flag another thread may set to stop the call; it then ends `undecided` with
  /// the reason "stopped" (the Python bindings set it on Ctrl-C). The flag must outlive the call.
  const std::atomic<bool>* stop = nullptr;
  /// No CLI flag: `cagecheck energy` sets it.
  std::optional<Ceiling> ceiling;
  /// No CLI flag: certified mode starts from these arcs, [lo, hi] in radians, instead of the
  /// uniform first partition: typically an earlier verify's final arcs of the same object
  /// (VerifyReport::arc_spans), as IncrementalVerifier passes them. Each first arc is split while
  /// a start arc it overlaps is narrower, up to max_arcs; the arcs are halvings like any others,
  /// so the proof is what it would be (docs/theory.md, "Starting from earlier arcs"): only where
  /// the work begins changes, and with it the time and, under a limit, the verdict.
  std::vector<std::pair<double, double>> start_arcs;
};

/// Whether another thread has asked the call to stop (VerifyOptions::stop set and raised).
inline bool stop_requested(const VerifyOptions& options) {
  return options.stop && options.stop->load(std::memory_order_relaxed);
}

}  // namespace cagecheck
