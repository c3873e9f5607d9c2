// The robots' trail colours.

#include "cohort/render/robot_palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace cohort::render {
namespace {

// Picked to be told apart on white, next to each other and from the overlay's own
// colours (dark obstacles, pale area fills, DarkSeaGreen trees).
constexpr std::array<Rgb, kRobotPaletteSize> kPalette{{
    {31, 95, 191},    // blue
    {212, 55, 28},    // red
    {26, 152, 80},    // green
    {142, 59, 184},   // purple
    {224, 138, 0},    // orange
    {0, 163, 180},    // teal
    {194, 24, 91},    // magenta
    {107, 142, 35},   // olive
    {92, 64, 51},     // dark brown
    {255, 95, 162},   // pink
}};

std::uint8_t channel(double fraction) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(fraction, 0.0, 1.0) * 255.0));
}

// HSV to RGB, hue in turns [0, 1).
Rgb from_hsv(double hue, double saturation, double value) {
  const double h = hue * 6.0;
  const int sector = static_cast<int>(std::floor(h)) % 6;
  const double f = h - std::floor(h);
  const double p = value * (1.0 - saturation);
  const double q = value * (1.0 - saturation * f);
  const double t = value * (1.0 - saturation * (1.0 - f));
  switch (sector) {
    case 0: return {channel(value), channel(t), channel(p)};
    case 1: return {channel(q), channel(value), channel(p)};
    case 2: return {channel(p), channel(value), channel(t)};
    case 3: return {channel(p), channel(q), channel(value)};
    case 4: return {channel(t), channel(p), channel(value)};
    default: return {channel(value), channel(p), channel(q)};
  }
}

}  // namespace

Rgb robot_colour(std::size_t index) {
  if (index < kPalette.size()) return kPalette[index];
  // The golden-angle step spreads any number of further hues without repeating.
  constexpr double kGoldenTurn = 0.6180339887498949;
  const double hue = std::fmod(static_cast<double>(index - kPalette.size()) * kGoldenTurn, 1.0);
  return from_hsv(hue, 0.75, 0.80);
}

}  // namespace cohort::render
