// Umbrella header of the cagecheck library: every public header, one room (folder) of the design
// each (docs/architecture.md).
#pragma once

#include <cagecheck/closure/verify.hpp>
#include <cagecheck/decentral/crosscheck.hpp>
#include <cagecheck/decentral/decentralized.hpp>
#include <cagecheck/geometry/disc_polygon.hpp>
#include <cagecheck/geometry/rational.hpp>
#include <cagecheck/geometry/rotation.hpp>
#include <cagecheck/geometry/vec2.hpp>
#include <cagecheck/io/batch_line.hpp>
#include <cagecheck/io/decentral_report.hpp>
#include <cagecheck/io/energy_report.hpp>
#include <cagecheck/io/margin_report.hpp>
#include <cagecheck/io/nearest_name.hpp>
#include <cagecheck/io/scene_file.hpp>
#include <cagecheck/io/slice_report.hpp>
#include <cagecheck/io/trajectory_file.hpp>
#include <cagecheck/io/verify_report.hpp>
#include <cagecheck/io/witness_file.hpp>
#include <cagecheck/quality/escape_energy.hpp>
#include <cagecheck/quality/robustness_margin.hpp>
#include <cagecheck/render/html_report.hpp>
#include <cagecheck/render/quality_pictures.hpp>
#include <cagecheck/render/render_svg.hpp>
#include <cagecheck/render/slice_drawing.hpp>
#include <cagecheck/render/trajectory_page.hpp>
#include <cagecheck/scene/generate.hpp>
#include <cagecheck/scene/scene.hpp>
#include <cagecheck/sim/interval_check.hpp>
#include <cagecheck/sim/potential_fields.hpp>
#include <cagecheck/sim/simulate.hpp>
#include <cagecheck/sim/trajectory_check.hpp>
#include <cagecheck/slice/free_slice.hpp>
#include <cagecheck/witness/witness_validator.hpp>
