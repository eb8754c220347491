// One exact slice of the object's configuration space at a fixed orientation (docs/theory.md,
// "Configuration space and slices").
#pragma once

#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/scene/scene.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cagecheck {

/// What is known of a yes/no property of the exact slice, from its two polygonal bounds.
enum class Knowledge { Yes, No, Unknown };

/// Options for computing a slice; each maps to one CLI flag (docs/cli.md).
struct SliceOptions {
  int disc_vertices = 32;       ///< corners of the first disc polygons
  int max_disc_vertices = 512;  ///< refinement stops here (doubling from disc_vertices)
};

/// The reference point's free component in one polygonal bound of the slice.
struct FreeComponent {
  bool start_free = false;  ///< the reference point is in this bound's free set
  bool bounded = false;     ///< the component misses the arrangement's unbounded face
  /// Exact area; empty when unbounded or when the start is not free.
  std::optional<Rational> area;
  /// Exact squared largest distance from the start to a point of the component; empty when
  /// unbounded or when the start is not free.
  std::optional<Rational> farthest_squared;
  bool reaches_threshold = false;  ///< has a point farther than the threshold (unbounded: yes)
  bool isolated_point = false;     ///< the component is the start point alone
};

/// One polygonal bound of the exact slice: robots as inscribed polygons give a free set that
/// contains the exact one (outer), circumscribed polygons one that it contains (inner).
struct SliceBound {
  DiscBound disc = DiscBound::Inscribed;
  int disc_vertices = 0;
  FreeComponent component;
  std::size_t arrangement_vertices = 0;
  std::size_t arrangement_edges = 0;
  std::size_t arrangement_faces = 0;
  std::size_t free_components = 0;  ///< number of components of the whole free set
};

/// The slice at one exact orientation, with what its bounds prove about the exact slice.
struct SliceReport {
  ExactRotation rotation;
  double requested_radians = 0.0;
  double angle_error = 0.0;  ///< rigorous bound on |angle(rotation) - requested|
  Point2 reference;
  std::optional<Rational> threshold;
  std::vector<Penetration> penetrations;  ///< exact test at this orientation
  SliceBound outer;  ///< inscribed disc polygons: free set contains the exact one
  SliceBound inner;  ///< circumscribed disc polygons: free set inside the exact one
  Knowledge bounded = Knowledge::Unknown;
  Knowledge reaches_threshold = Knowledge::Unknown;
  int refinements = 0;  ///< how many times the disc polygons were doubled
  double seconds = 0.0;

  bool penetrating() const { return !penetrations.empty(); }
};

/// Computes the slice at `rotation`, refining the disc polygons until the outer and inner bounds
/// agree on boundedness and on reaching the threshold, or `options.max_disc_vertices` is reached.
/// `requested_radians` and `angle_error` describe the rotation itself (angle_error 0 when its angle
/// is exactly known).
SliceReport compute_slice(const Scene& scene, const ExactRotation& rotation,
                          const SliceOptions& options = {});

/// The slice at the exact rotation nearest `radians` within `tolerance` (rotation_near), with the
/// requested angle and the rigorous angle error recorded in the report.
SliceReport compute_slice_near(const Scene& scene, double radians, double tolerance,
                               const SliceOptions& options = {});

}  // namespace cagecheck
