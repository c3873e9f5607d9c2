#include "cohort/sim/sensors/spatial_grid.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::sim {
namespace {

// Cells are numbered with 32 bits.
constexpr std::size_t kCellLimit = std::size_t{1} << 31;

// Squared distance from `p` to the box [lo, hi].
double box_distance_squared(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return dx * dx + dy * dy;
}

// True when `out` already holds the entry added `index`-th.
bool listed(const std::vector<SpatialGrid::Entry>& out, std::uint32_t index) {
  for (const SpatialGrid::Entry& o : out)
    if (o.index == index) return true;
  return false;
}

}  // namespace

bool validate(const SpatialGridConfig& c, std::string* error) {
  runtime::ConfigCheck check("spatial_grid", error);
  check.positive("cell_size_m", c.cell_size_m);
  if (check.ok() && !(c.max_cells >= 1 && c.max_cells <= kCellLimit))
    check.fail("max_cells", static_cast<double>(c.max_cells), "must be in [1, " + runtime::ConfigCheck::number(static_cast<double>(kCellLimit)) + "]");
  return check.ok();
}

SpatialGrid::SpatialGrid(const SpatialGridConfig& config) : config_(config) {
  if (!validate(config_, nullptr)) config_ = SpatialGridConfig{};
}

void SpatialGrid::reserve(std::size_t entries, std::size_t cell_slots) {
  entries_.reserve(entries);
  slots_.reserve(cell_slots);
  cell_items_.reserve(cell_slots);
}

void SpatialGrid::clear() {
  entries_.clear();
  slots_.clear();
  cell_items_.clear();
  built_ = false;
  max_radius_m_ = 0.0;
}

bool SpatialGrid::add_point(std::int32_t id, const Vec2& centre_m, double radius_m) {
  if (!runtime::is_finite(centre_m) || !(radius_m >= 0.0) || !std::isfinite(radius_m)) return false;
  Entry e;
  e.id = id;
  e.index = static_cast<std::uint32_t>(entries_.size());
  e.a_m = centre_m;
  e.b_m = centre_m;
  e.radius_m = radius_m;
  entries_.push_back(e);
  built_ = false;
  return true;
}

bool SpatialGrid::add_segment(std::int32_t id, const Vec2& a_m, const Vec2& b_m) {
  if (!runtime::is_finite(a_m) || !runtime::is_finite(b_m)) return false;
  Entry e;
  e.id = id;
  e.index = static_cast<std::uint32_t>(entries_.size());
  e.a_m = a_m;
  e.b_m = b_m;
  e.segment = true;
  entries_.push_back(e);
  built_ = false;
  return true;
}

std::size_t SpatialGrid::column_of(double x) const {
  const double f = std::floor((x - min_m_.x()) * inverse_cell_);
  if (!(f > 0.0)) return 0;  // also NaN
  const double last = static_cast<double>(columns_ - 1);
  return f >= last ? columns_ - 1 : static_cast<std::size_t>(f);
}

std::size_t SpatialGrid::row_of(double y) const {
  const double f = std::floor((y - min_m_.y()) * inverse_cell_);
  if (!(f > 0.0)) return 0;
  const double last = static_cast<double>(rows_ - 1);
  return f >= last ? rows_ - 1 : static_cast<std::size_t>(f);
}

void SpatialGrid::add_segment_cells(std::uint32_t index) {
  Entry& e = entries_[index];
  // A small tolerance makes a segment that runs along a cell border count in both
  // cells: rounding may give some extra cells, never a missing one.
  const double eps = 1e-7 * cell_m_;
  const Vec2 d = e.b_m - e.a_m;
  const std::size_t first_row = row_of(std::min(e.a_m.y(), e.b_m.y()) - eps);
  const std::size_t last_row = row_of(std::max(e.a_m.y(), e.b_m.y()) + eps);
  std::size_t count = 0;
  for (std::size_t row = first_row; row <= last_row; ++row) {
    // The part of the segment inside this row's band (the border rows are open
    // outward, as cell_of clamps to them).
    const double lo = row == 0 ? -std::numeric_limits<double>::infinity()
                               : min_m_.y() + static_cast<double>(row) * cell_m_ - eps;
    const double hi = row + 1 == rows_ ? std::numeric_limits<double>::infinity()
                                       : min_m_.y() + static_cast<double>(row + 1) * cell_m_ + eps;
    double t0 = 0.0, t1 = 1.0;
    if (d.y() != 0.0) {
      const double ta = (lo - e.a_m.y()) / d.y();
      const double tb = (hi - e.a_m.y()) / d.y();
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
      if (t0 > t1) continue;
    }
    const double xa = e.a_m.x() + t0 * d.x();
    const double xb = e.a_m.x() + t1 * d.x();
    const std::size_t first_column = column_of(std::min(xa, xb) - eps);
    const std::size_t last_column = column_of(std::max(xa, xb) + eps);
    for (std::size_t column = first_column; column <= last_column; ++column) {
      slots_.push_back({static_cast<std::uint32_t>(row * columns_ + column), index});
      ++count;
    }
  }
  e.multi_cell = count > 1;
}

void SpatialGrid::build() {
  slots_.clear();
  cell_items_.clear();
  max_radius_m_ = 0.0;
  if (entries_.empty()) {
    min_m_ = Vec2::Zero();
    cell_m_ = config_.cell_size_m;
    inverse_cell_ = 1.0 / cell_m_;
    columns_ = rows_ = 1;
    cell_start_.assign(2, 0);
    built_ = true;
    return;
  }

  Vec2 lo = entries_.front().a_m, hi = lo;
  for (const Entry& e : entries_) {
    lo = lo.cwiseMin(e.a_m).cwiseMin(e.b_m);
    hi = hi.cwiseMax(e.a_m).cwiseMax(e.b_m);
    max_radius_m_ = std::max(max_radius_m_, e.radius_m);
  }
  min_m_ = lo;
  const Vec2 extent = hi - lo;
  cell_m_ = config_.cell_size_m;
  for (;;) {
    // Extents beyond 2^52 cells cannot be counted exactly; doubling gets below that.
    const double cx = std::floor(extent.x() / cell_m_) + 1.0;
    const double cy = std::floor(extent.y() / cell_m_) + 1.0;
    if (cx * cy <= static_cast<double>(config_.max_cells)) {
      columns_ = static_cast<std::size_t>(cx);
      rows_ = static_cast<std::size_t>(cy);
      break;
    }
    cell_m_ *= 2.0;
  }
  inverse_cell_ = 1.0 / cell_m_;

  for (std::size_t i = 0; i < entries_.size(); ++i) {
    Entry& e = entries_[i];
    if (e.segment) {
      add_segment_cells(static_cast<std::uint32_t>(i));
    } else {
      e.multi_cell = false;
      slots_.push_back({static_cast<std::uint32_t>(cell_of(e.a_m)), static_cast<std::uint32_t>(i)});
    }
  }

  // Counting sort by cell; stable, so each cell keeps the order entries were added.
  const std::size_t cells = columns_ * rows_;
  cell_start_.assign(cells + 1, 0);
  for (const Slot& s : slots_) ++cell_start_[s.cell + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  cell_items_.resize(slots_.size());
  for (const Slot& s : slots_) cell_items_[cursor_[s.cell]++] = entries_[s.entry];
  built_ = true;
}

void SpatialGrid::query(const Vec2& centre_m, double radius_m, std::vector<Entry>& out) const {
  out.clear();
  if (!built_ || entries_.empty()) return;
  if (!runtime::is_finite(centre_m) || !(radius_m >= 0.0) || !std::isfinite(radius_m)) return;
  const double r = radius_m + max_radius_m_;
  const std::size_t c0 = column_of(centre_m.x() - r), c1 = column_of(centre_m.x() + r);
  const std::size_t r0 = row_of(centre_m.y() - r), r1 = row_of(centre_m.y() + r);
  const double r2 = r * r;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t row = r0; row <= r1; ++row) {
    // Border cells hold everything beyond them, so they reach out to infinity.
    const double y_lo = row == 0 ? -inf : min_m_.y() + static_cast<double>(row) * cell_m_;
    const double y_hi = row + 1 == rows_ ? inf : min_m_.y() + static_cast<double>(row + 1) * cell_m_;
    for (std::size_t column = c0; column <= c1; ++column) {
      const double x_lo = column == 0 ? -inf : min_m_.x() + static_cast<double>(column) * cell_m_;
      const double x_hi = column + 1 == columns_ ? inf : min_m_.x() + static_cast<double>(column + 1) * cell_m_;
      if (box_distance_squared(centre_m, {x_lo, y_lo}, {x_hi, y_hi}) > r2) continue;
      const std::size_t cell = row * columns_ + column;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const Entry& e = cell_items_[k];
        // A segment crossing several of the scanned cells is reported from the first.
        if (e.multi_cell && listed(out, e.index)) continue;
        out.push_back(e);
      }
    }
  }
}

}  // namespace cohort::sim
