#pragma once
/// A uniform grid over the plane that finds the points, circles and segments near a
/// place without looking at all of them: the simulated sensors' index of robots,
/// obstacles, walls and objects, rebuilt every tick without allocating once warm.

#include "cohort/runtime/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cohort::sim {

using runtime::Vec2;

struct SpatialGridConfig {
  /// Side of a cell. Best near the typical query radius (a query then looks at 2 x 2
  /// to 3 x 3 cells).
  double cell_size_m = 50.0;
  /// Upper bound on the cell count: when the entries spread wider than
  /// `max_cells` cells of `cell_size_m`, the grid doubles its cell size until they fit,
  /// so memory stays bounded whatever the scene (queries then scan more per cell).
  std::size_t max_cells = std::size_t{1} << 20;
};

/// cell_size_m > 0 and finite, max_cells >= 1. Message as
/// "spatial_grid.cell_size_m = 0: must be > 0".
bool validate(const SpatialGridConfig& config, std::string* error);

/// Entries are added between `clear()` and `build()`; `query` reads the last build.
///
/// The grid covers the bounding box of what was added (so it needs no world size);
/// each point lies in one cell, each segment in every cell it crosses. `build` is
/// O(entries + cells crossed + cells), `query` O(cells overlapped + candidates).
/// Memory is kept across `clear()`, so after the first few builds of a scene of
/// steady size neither `build` nor `query` allocates (an output vector given to
/// `query` keeps its capacity too).
///
/// Not thread-safe for writing; any number of threads may `query` a built grid at once
/// (each with its own output vector).
class SpatialGrid {
 public:
  /// One indexed thing. A point has `a_m == b_m`; a segment runs from `a_m` to `b_m`.
  struct Entry {
    std::int32_t id = -1;        ///< The caller's id, returned as it was given.
    std::uint32_t index = 0;     ///< Position in the order of adding (for `entry()`).
    Vec2 a_m = Vec2::Zero();     ///< The point or circle centre; a segment's first end.
    Vec2 b_m = Vec2::Zero();     ///< A segment's second end (== a_m for a point).
    double radius_m = 0.0;       ///< A circle's radius; 0 for points and segments.
    bool segment = false;
    bool multi_cell = false;     ///< Set by `build` for a segment found in more than one cell.
  };

  /// An invalid `config` (see `validate`) is replaced by the defaults.
  explicit SpatialGrid(const SpatialGridConfig& config = {});

  /// Reserves room for `entries` entries and `cell_slots` (entry, cell) pairs, so the
  /// first builds do not grow the vectors step by step. Allocates.
  void reserve(std::size_t entries, std::size_t cell_slots);

  /// Forgets the entries (and the last build) but keeps the memory.
  void clear();

  /// Adds a point, or a circle when `radius_m > 0`. Returns false (and adds nothing)
  /// when the centre is not finite or the radius is negative or not finite.
  bool add_point(std::int32_t id, const Vec2& centre_m, double radius_m = 0.0);
  /// Adds a segment `a_m`..`b_m` (a point when they are equal). Returns false (and adds
  /// nothing) when an end is not finite.
  bool add_segment(std::int32_t id, const Vec2& a_m, const Vec2& b_m);

  /// Indexes everything added since `clear()`. Must be called before `query` sees the
  /// entries; adding after a build needs another build.
  void build();

  /// The candidates near `centre_m`: `out` is cleared and receives a copy of every
  /// entry stored in a cell that the circle of `radius_m` around
  /// `centre_m`, widened by the largest circle radius added, overlaps. Every point or
  /// circle whose edge comes within `radius_m` of the centre, and every segment that
  /// does, is among them; others may be too, so callers test the exact distance.
  /// Each entry appears once. Order: cells row by row (south to north, west to east
  /// within a row), and within a cell the order the entries were added -- never
  /// pointer or hash order, so equal scenes give equal lists. A negative or non-finite
  /// radius or a non-finite centre gives an empty list.
  void query(const Vec2& centre_m, double radius_m, std::vector<Entry>& out) const;

  /// The entry added `index`-th since the last `clear()` (index < size()).
  const Entry& entry(std::uint32_t index) const { return entries_[index]; }
  /// Entries added since the last `clear()`.
  std::size_t size() const { return entries_.size(); }
  /// True when the entries added are all indexed.
  bool built() const { return built_; }

  /// The cell size the last build used (>= config's, larger only to honour max_cells).
  double cell_size_m() const { return cell_m_; }
  /// Columns and rows of the last build.
  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  /// Row-major index (row * columns + column) of the cell holding `p_m`; a place outside
  /// the grid counts in the nearest border cell. Only meaningful after `build`.
  std::size_t cell_of(const Vec2& p_m) const { return row_of(p_m.y()) * columns_ + column_of(p_m.x()); }

 private:
  std::size_t column_of(double x) const;
  std::size_t row_of(double y) const;
  void add_segment_cells(std::uint32_t index);

  struct Slot {
    std::uint32_t cell;
    std::uint32_t entry;
  };

  SpatialGridConfig config_;
  std::vector<Entry> entries_;
  std::vector<Slot> slots_;                 // (cell, entry) pairs in entry order
  std::vector<std::uint32_t> cell_start_;   // cells + 1 offsets into cell_entries_
  std::vector<std::uint32_t> cursor_;       // fill positions while sorting
  std::vector<Entry> cell_items_;           // copies of the entries, by cell then entry:
                                            // a query reads them in one sweep
  Vec2 min_m_ = Vec2::Zero();
  double cell_m_ = 0.0;
  double inverse_cell_ = 0.0;
  double max_radius_m_ = 0.0;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  bool built_ = false;
};

}  // namespace cohort::sim
