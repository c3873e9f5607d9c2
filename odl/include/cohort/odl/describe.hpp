#pragma once
/// A readable summary of an overlay, as `simserver --check` prints it.

#include "cohort/odl/overlay.hpp"

#include <string>

namespace cohort::odl {

/// The overlay in plain text: its file, scenario, site, origin, mission area and maps
/// (one line each, "-" when absent), the measure count by kind in keyword order, then
/// one line per measure in file order with its keyword, quoted name ('*' after the
/// closing quote when hidden), points, size and, for objects, mobility and colour.
/// Numbers are written in their shortest exact form (50, 0.85, -200). Ends with '\n'.
std::string describe(const Overlay& overlay);

}  // namespace cohort::odl
