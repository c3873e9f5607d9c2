// The scale bar's round length.

#include "cohort/render/scale_bar.hpp"

#include <array>
#include <cmath>

namespace cohort::render {
namespace {

// m x 10^k computed so that the result is the double nearest to the exact value:
// integers times exact powers of ten for k >= 0, one correctly rounded division below.
double round_length(int mantissa, int exponent) {
  double power = 1.0;
  for (int i = 0; i < std::abs(exponent); ++i) power *= 10.0;
  return exponent >= 0 ? mantissa * power : mantissa / power;
}

}  // namespace

double scale_bar_length_m(double view_width_m) {
  if (!(view_width_m > 0.0) || !std::isfinite(view_width_m)) return 1.0;
  const double target = view_width_m / 5.0;
  // A relative slack so that a width of exactly 10 m gives 2 m despite rounding in
  // the division and the logarithm.
  const double limit = target * (1.0 + 1e-9);
  int exponent = static_cast<int>(std::floor(std::log10(target)));
  if (round_length(1, exponent) > limit) --exponent;
  if (round_length(1, exponent + 1) <= limit) ++exponent;
  for (const int mantissa : std::array{5, 2, 1}) {
    const double length = round_length(mantissa, exponent);
    if (length <= limit) return length;
  }
  return round_length(1, exponent);
}

}  // namespace cohort::render
