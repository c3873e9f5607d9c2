#pragma once
/// An opaque 8-bit-per-channel colour, as pictures and X11 colour names give them.

#include <cstdint>

namespace cohort::render {

/// Red, green and blue, 0-255 each.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  /// Each channel as a fraction in [0, 1], as cairo takes them.
  constexpr double red() const { return r / 255.0; }
  constexpr double green() const { return g / 255.0; }
  constexpr double blue() const { return b / 255.0; }

  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

}  // namespace cohort::render
