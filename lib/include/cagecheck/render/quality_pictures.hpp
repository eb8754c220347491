// Pictures of a cage's quality (docs/rendering.md, "Pictures of a cage's quality"): the scene
// shrunk by the margin's lower bound, the breaking perturbation and its escape, the escape that
// gives an energy's upper bound with its highest pose, and a trajectory's frames and intervals as
// a strip over time. `margin`, `energy`, `report` and `verify-trajectory --report` draw them.
#pragma once

#include <cagecheck/quality/escape_energy.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/render/render_svg.hpp>
#include <cagecheck/sim/trajectory_check.hpp>

#include <string>
#include <vector>

namespace cagecheck {

/// The scene shrunk by the margin's lower bound (radii reduced, obstacles eroded when the report
/// says so), proven caged, the file's robots dashed; empty when there is no lower bound. `base`
/// gives size and ids.
std::string margin_lower_svg(const Scene& scene, const MarginReport& report,
                             PictureOptions base = {});

/// The breaking perturbation with its validated escape, the file's robots dashed; empty when none
/// was found.
std::string margin_breaking_svg(const Scene& scene, const MarginReport& report,
                                PictureOptions base = {});

/// A scene that escapes: every radius grown by the clearance's lower bound, with the escape that
/// proves it; empty when the report has no clearance.
std::string escape_clearance_svg(const Scene& scene, const MarginReport& report,
                                 PictureOptions base = {});

/// The escape giving the energy's upper bound, its highest pose outlined (the scene drawn with
/// its reference point at the centre of mass, as the witness is); empty without a witness.
std::string energy_escape_svg(const Scene& scene, const EnergyReport& report,
                              PictureOptions base = {});

/// A trajectory as two rows over time: each frame's verdict, and with `--continuous` each
/// interval's (caged throughout, not proven, lost), with the first proven frame marked.
std::string trajectory_strip_svg(const Trajectory& trajectory,
                                 const std::vector<FrameVerdict>& verdicts,
                                 const TrajectoryCheck& check);

}  // namespace cagecheck
