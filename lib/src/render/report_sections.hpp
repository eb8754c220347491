// Pieces of the HTML pages (docs/rendering.md) shared by `report` and `verify-trajectory
// --report`: a table of facts, an SVG picture placed inline, and the sections of a cage's quality
// (margin, energy). Doubles only, for display; the numbers come from the exact reports.
#pragma once

#include <cagecheck/quality/caging_region.hpp>
#include <cagecheck/quality/escape_energy.hpp>
#include <cagecheck/quality/robustness_margin.hpp>

#include <string>
#include <utility>
#include <vector>

namespace cagecheck::detail {

using FactRows = std::vector<std::pair<std::string, std::string>>;

/// A two-column table (class "facts"), every cell escaped.
std::string facts_html(const FactRows& rows, const std::string& id = {});

/// A standalone SVG document as a figure of an HTML page (its XML declaration dropped), with a
/// caption (escaped); empty when `svg` is.
std::string figure_html(const std::string& svg, const std::string& id, const std::string& caption);

/// "0.2266 (exact 29/128)".
std::string exact_text(const Rational& value);

/// `report --margin`: the bracket, what it proves, and the pictures (shrunk scene, breaking
/// perturbation; for a scene that escapes, the clearance).
std::string margin_section(const Scene& scene, const MarginReport& report);

/// `report --gravity`: the energy bracket and the escape whose highest pose gives its upper end.
std::string energy_section(const Scene& scene, const EnergyReport& report);

/// The caging region of one robot: its classes' areas, what holds beyond the default box, the
/// decentralized map's areas when computed, and the picture `region --svg` draws.
std::string region_section(const Scene& scene, const RegionReport& report);

}  // namespace cagecheck::detail
