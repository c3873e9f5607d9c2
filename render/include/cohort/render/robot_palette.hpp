#pragma once
/// The fixed colours robots' trails are drawn in, one per robot by its index.

#include "cohort/render/rgb.hpp"

#include <cstddef>

namespace cohort::render {

/// How many hand-picked, well separated colours the palette starts with.
inline constexpr std::size_t kRobotPaletteSize = 10;

/// The colour of the robot at `index` (its place in the run record). The first
/// `kRobotPaletteSize` are fixed; later indices step the hue by the golden angle at
/// fixed saturation and value. The same index always gives the same colour.
Rgb robot_colour(std::size_t index);

}  // namespace cohort::render
