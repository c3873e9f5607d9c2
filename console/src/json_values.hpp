#pragma once
// How the console's JSON writes numbers and colours: what the page draws needs no
// more than a thousandth, and the shortest form of a rounded number is short.

#include "cohort/render/rgb.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace cohort::console {

/// `x` rounded to a thousandth; 0 for a value that is not finite (JSON has no NaN).
inline double thousandths(double x) { return std::isfinite(x) ? std::round(x * 1000.0) / 1000.0 : 0.0; }

/// "#rrggbb".
inline std::string hex_colour(const render::Rgb& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

}  // namespace cohort::console
