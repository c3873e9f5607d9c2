#pragma once
/// X11 colour names ("DarkSeaGreen", "purple", "orange"), as MissionLab's overlays
/// give the colours of objects, mapped to RGB.

#include "cohort/render/rgb.hpp"

#include <optional>
#include <string_view>

namespace cohort::render {

/// The RGB value of an X11 colour name, with X11's values (so "green" is 0,255,0 and
/// "purple" 160,32,240, not the CSS ones). Case, spaces and underscores are ignored
/// ("dark sea green" = "DarkSeaGreen"), "grey" and "gray" are the same, and
/// "#rrggbb" is read as hex. Unknown names give nullopt.
std::optional<Rgb> x11_colour(std::string_view name);

/// The colour an object of colour `name` is drawn in: `x11_colour(name)`, or X11's
/// grey (190,190,190) for an unknown or empty name, which is not an error.
Rgb object_colour(std::string_view name);

}  // namespace cohort::render
