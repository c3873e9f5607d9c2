#include "cohort/runtime/schemas/avoid_past.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime {

namespace {

// Grid indices are int32: positions beyond this many cells from the origin are not
// remembered (2^31 cells of 5 m is ten million kilometres).
constexpr double kMaxCellIndex = 2147483520.0;

Vec2 cell_centre(const AvoidPastCell& cell, double cell_size_m) {
  return {(static_cast<double>(cell.ix) + 0.5) * cell_size_m, (static_cast<double>(cell.iy) + 0.5) * cell_size_m};
}

}  // namespace

bool validate(const AvoidPastConfig& c, std::string* error) {
  ConfigCheck check("avoid_past", error);
  check.positive("cell_size_m", c.cell_size_m);
  check.not_below("radius_m", c.radius_m, "cell_size_m", c.cell_size_m);
  check.positive("cruise_speed_mps", c.cruise_speed_mps);
  check.non_negative("free_visits", c.free_visits);
  check.positive("unit_visits", c.unit_visits);
  check.non_negative("decay_time_s", c.decay_time_s);
  check.positive("max_magnitude", c.max_magnitude);
  check.in_range("capacity_cells", static_cast<double>(c.capacity_cells), 1.0, static_cast<double>(kAvoidPastMaxCells));
  return check.ok();
}

Vec2 avoid_past_vector(const AvoidPastConfig& c, const AvoidPastCell* cells, std::size_t count,
                       const Vec2& position_m) {
  if (!is_finite(position_m)) return Vec2::Zero();
  const double r = c.radius_m;
  const double r2 = r * r;
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const AvoidPastCell& cell = cells[i];
    const double excess = cell.visits - c.free_visits;
    if (!(excess > 0.0) || !std::isfinite(excess)) continue;
    const Vec2 away = position_m - cell_centre(cell, c.cell_size_m);
    const double d2 = away.squaredNorm();
    if (!(d2 > 0.0) || d2 >= r2) continue;
    const double d = std::sqrt(d2);
    const double weight = (excess / c.unit_visits) * (1.0 - d / r);
    sum += away * (weight / d);
  }
  // A half-plane of cells, each one unit over free_visits, sums at its edge to
  // integral of (1 - d/R) cos(theta) over the half disc / c^2 = R^2 / (3 c^2).
  sum *= 3.0 * c.cell_size_m * c.cell_size_m / r2;
  if (!is_finite(sum)) return Vec2::Zero();
  return clip_length(sum, c.max_magnitude);
}

Vec2 AvoidPast::step(const Vec2& position_m, double time_s) {
  double dt_s = 0.0;
  if (std::isfinite(time_s)) {
    if (has_time_ && time_s > last_time_s_) dt_s = std::min(time_s - last_time_s_, kAvoidPastMaxStepS);
    last_time_s_ = time_s;
    has_time_ = true;
  }
  const double keep = dt_s > 0.0 && config_.decay_time_s > 0.0 ? std::exp(-dt_s / config_.decay_time_s) : 1.0;
  const double gx = std::floor(position_m.x() / config_.cell_size_m);
  const double gy = std::floor(position_m.y() / config_.cell_size_m);
  const bool placed = is_finite(position_m) && std::abs(gx) < kMaxCellIndex && std::abs(gy) < kMaxCellIndex;
  const auto ix = placed ? static_cast<std::int32_t>(gx) : 0;
  const auto iy = placed ? static_cast<std::int32_t>(gy) : 0;
  // One pass: every cell forgets by the time since the last step, and the robot's is found.
  std::size_t at = count_;
  for (std::size_t i = 0; i < count_; ++i) {
    cells_[i].visits *= keep;
    if (placed && at == count_ && cells_[i].ix == ix && cells_[i].iy == iy) at = i;
  }
  if (!placed) return Vec2::Zero();
  if (at == count_) {
    if (count_ < config_.capacity_cells) {
      ++count_;
    } else {
      // Full: the cell visited longest ago makes room (the first of equals).
      at = 0;
      for (std::size_t i = 1; i < count_; ++i)
        if (cells_[i].last_visit_s < cells_[at].last_visit_s) at = i;
    }
    cells_[at] = AvoidPastCell{ix, iy, 0.0, last_time_s_};
  }
  // One visit is a crossing at cruise speed: cell_size / cruise_speed seconds.
  const double visits = dt_s * config_.cruise_speed_mps / config_.cell_size_m;
  if (visits > 0.0 && std::isfinite(visits)) cells_[at].visits += visits;
  cells_[at].last_visit_s = last_time_s_;
  return avoid_past_vector(config_, cells_.data(), count_, position_m);
}

void AvoidPast::configure(const AvoidPastConfig& config) {
  const bool new_grid = config.cell_size_m != config_.cell_size_m;
  config_ = config;
  if (new_grid) {
    count_ = 0;
    return;
  }
  shrink_to(config_.capacity_cells);
}

void AvoidPast::clear() {
  count_ = 0;
  has_time_ = false;
  last_time_s_ = 0.0;
}

void AvoidPast::shrink_to(std::size_t capacity) {
  while (count_ > capacity) {
    std::size_t oldest = 0;
    for (std::size_t i = 1; i < count_; ++i)
      if (cells_[i].last_visit_s < cells_[oldest].last_visit_s) oldest = i;
    std::copy(cells_.begin() + static_cast<std::ptrdiff_t>(oldest) + 1,
              cells_.begin() + static_cast<std::ptrdiff_t>(count_), cells_.begin() + static_cast<std::ptrdiff_t>(oldest));
    --count_;
  }
}

}  // namespace cohort::runtime
