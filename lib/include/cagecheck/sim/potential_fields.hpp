// The potential fields of the paper's controllers (Wang & Kumar, section 2.2, eqs. 4-6), in
// doubles: they drive a simulation, never a verdict (docs/theory.md, "Exactness"). Every frame a
// simulation records is converted to an exact scene and verified on its own.
#pragma once

#include <cagecheck/geometry/vec2.hpp>
#include <cagecheck/scene/scene.hpp>

#include <vector>

namespace cagecheck {

/// Eq. (4), the approach field: beta_obj = -|p - p_d|^(2k-1) (p - p_d), pulling the robot at `p`
/// to its desired point `p_d` on the object's standoff curve. k >= 1.
Vec2 approach_force(Vec2 p, Vec2 p_d, int k);

/// Eq. (5), between robots i and j: zero beyond the sensor range L_sen, otherwise
/// -((|p_i - p_j|^(2k) - P_d^(2k)) / |p_i - p_j|) (p_i - p_j): repulsion closer than the desired
/// separation P_d, attraction beyond it, zero at exactly P_d.
Vec2 pair_force(Vec2 p_i, Vec2 p_j, double separation, int k, double sensor_range);

/// Eq. (6), the spin field: of length beta_spin and perpendicular to the approach force, the
/// perpendicular that circles the object's centre counter-clockwise (every robot the same way;
/// the paper leaves the sense open). Where
/// the approach force vanishes (the robot on its curve) its direction is undefined; the
/// perpendicular of `from_centre` (the object's centre to the robot) is used then.
Vec2 spin_force(Vec2 approach, Vec2 from_centre, double beta_spin);

/// The curve of desired points p_d(theta) of eq. (4): the boundary of the object grown by
/// `offset` (a robot's radius plus a standoff), which every ray from the object's centre meets
/// once when the object is star-shaped about it (the paper's assumption 1). theta is the robot's
/// bearing from the centre. Stored relative to the centre: it moves with the object.
class StandoffCurve {
 public:
  /// `outer`: the object's outer ring, relative to its centre.
  StandoffCurve(const std::vector<Vec2>& outer, double offset);

  /// p_d at `bearing` (radians), relative to the centre: where the ray leaves the grown object.
  Vec2 at(double bearing) const;
  /// S(p_d), the length of the closed curve (sampled every 0.25 degree).
  double length() const { return length_; }
  double offset() const { return offset_; }

 private:
  double signed_distance(Vec2 p) const;  // to the object: negative inside
  std::vector<Vec2> outer_;
  double offset_;
  double reach_ = 0;  // beyond every point of the grown object
  double length_ = 0;
};

}  // namespace cagecheck
