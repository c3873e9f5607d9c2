#include "cohort/runtime/formation/stations.hpp"

#include <cmath>
#include <sstream>

namespace cohort::runtime {
namespace {

// Lateral slot (y, metres) of member `index` in a line abreast. The first half of
// the unit (by index) stands left of centre, from the centre outward; the rest stand
// right of it, from the centre outward. For odd sizes the left half takes the
// centre slot. For 4 robots: +s/2, +3s/2, -s/2, -3s/2, as the original.
double line_y(std::size_t n, std::size_t index, double s) {
  const std::size_t left = (n + 1) / 2;
  // Slot k counts from the left end: y_k = ((n-1)/2 - k) * s.
  const std::size_t k = index < left ? left - 1 - index : index;
  return (0.5 * static_cast<double>(n - 1) - static_cast<double>(k)) * s;
}

// Rank front-to-back of member `index` in a column: the even indices first, then
// the odd ones. For 4 robots the order is 0, 2, 1, 3, as the original.
std::size_t column_rank(std::size_t n, std::size_t index) {
  const std::size_t evens = (n + 1) / 2;
  return index % 2 == 0 ? index / 2 : evens + index / 2;
}

Vec2 line(std::size_t n, std::size_t i, double s) { return {0.0, line_y(n, i, s)}; }

Vec2 column(std::size_t n, std::size_t i, double s) {
  const double half = 0.5 * static_cast<double>(n - 1);
  return {(half - static_cast<double>(column_rank(n, i))) * s, 0.0};
}

// The wedge is the line with each member set back by its lateral distance (re-centred
// by the caller): inner members lead, outer members trail. For 4 robots: the original's.
Vec2 wedge(std::size_t n, std::size_t i, double s) {
  const double y = line_y(n, i, s);
  return {-std::abs(y), y};
}

// The diamond puts members on the perimeter of a square turned 45 degrees, evenly
// spaced by perimeter length, starting at the front vertex: member 0 at the front,
// then alternately the next free place on the left and on the right going back.
// Half-diagonal a = s n / 4, so neighbours are s*sqrt(2) apart as in the 4-robot
// original (front, left, right, rear at distance s).
Vec2 diamond(std::size_t n, std::size_t i, double s) {
  std::size_t slot;  // position counter-clockwise from the front vertex
  if (i == 0) {
    slot = 0;
  } else if (i % 2 == 1) {
    slot = (i + 1) / 2;
  } else {
    slot = n - i / 2;
  }
  const double a = s * static_cast<double>(n) / 4.0;
  // Perimeter parameter in units of sides: 4 sides, each from vertex to vertex.
  const double t = 4.0 * static_cast<double>(slot) / static_cast<double>(n);
  static constexpr double kVx[5] = {1, 0, -1, 0, 1};
  static constexpr double kVy[5] = {0, 1, 0, -1, 0};
  const auto side = static_cast<std::size_t>(std::floor(t)) % 4;
  const double f = t - std::floor(t);
  const double x = kVx[side] + f * (kVx[side + 1] - kVx[side]);
  const double y = kVy[side] + f * (kVy[side + 1] - kVy[side]);
  return {a * x, a * y};
}

// The uncentred station of member i in the shape's own orientation.
Vec2 raw_station(FormationShape shape, std::size_t n, std::size_t i, double s) {
  switch (shape) {
    case FormationShape::none: return Vec2::Zero();
    case FormationShape::line:
    case FormationShape::line_left:
    case FormationShape::line_right: return line(n, i, s);
    case FormationShape::column: return column(n, i, s);
    case FormationShape::diamond: return diamond(n, i, s);
    case FormationShape::wedge:
    case FormationShape::wedge_left:
    case FormationShape::wedge_right: return wedge(n, i, s);
    case FormationShape::sweep: return line(n, i, 2.0 * s);
  }
  return Vec2::Zero();
}

double variant_turn_rad(FormationShape shape) {
  switch (shape) {
    case FormationShape::line_left:
    case FormationShape::wedge_left: return kPi / 4;
    case FormationShape::line_right:
    case FormationShape::wedge_right: return -kPi / 4;
    default: return 0.0;
  }
}

}  // namespace

bool validate_formation(FormationShape shape, std::size_t unit_size, double spacing_m, std::string* error) {
  std::ostringstream msg;
  if (shape != FormationShape::none && unit_size < 2) {
    msg << "formation." << to_string(shape) << ": unit size = " << unit_size
        << ": a formation needs at least 2 robots";
  } else if (!(spacing_m > 0.0) || !std::isfinite(spacing_m)) {
    msg << "formation.spacing_m = " << spacing_m << ": must be > 0";
  } else {
    return true;
  }
  if (error) *error = msg.str();
  return false;
}

Vec2 station_offset(FormationShape shape, std::size_t n, std::size_t i, double s) {
  if (n < 2 || i >= n || shape == FormationShape::none) return Vec2::Zero();
  Vec2 mean = Vec2::Zero();
  for (std::size_t j = 0; j < n; ++j) mean += raw_station(shape, n, j, s);
  mean /= static_cast<double>(n);
  const Vec2 centred = raw_station(shape, n, i, s) - mean;
  const double turn = variant_turn_rad(shape);
  return turn == 0.0 ? centred : rotate(centred, turn);
}

}  // namespace cohort::runtime
