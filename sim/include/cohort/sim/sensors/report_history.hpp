#pragma once
/// The recent past of every robot's position, heading and speed, one record per
/// control tick in a ring of fixed capacity: where delayed or lost teammate reports
/// are read from.

#include "cohort/runtime/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cohort::sim {

/// One robot in one record.
struct ReportSample {
  runtime::Vec2 position_m = runtime::Vec2::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  bool present = false;  ///< False when the robot was absent or dead at that record.
};

/// Records for `robots` robots (numbered 0..robots-1 by the caller), the newest
/// `capacity` kept. Memory is allocated by `reset` only; recording never allocates.
class ReportHistory {
 public:
  ReportHistory() = default;

  /// Sizes the ring for `robots` robots and `capacity` records (>= 1) and forgets
  /// every record. Allocates.
  void reset(std::size_t robots, std::size_t capacity);
  /// Forgets every record, keeping the memory.
  void clear() { records_ = 0; }

  /// Starts a record taken at `time_s` (world tick `tick`), overwriting the oldest
  /// when full; every robot starts absent in it until `set`.
  void begin_record(double time_s, std::uint64_t tick);
  /// Fills robot `robot`'s sample in the newest record. Precondition: a record begun,
  /// robot < robots().
  void set(std::size_t robot, const runtime::Vec2& position_m, double heading_rad, double speed_mps);

  std::size_t robots() const { return robots_; }
  std::size_t capacity() const { return capacity_; }
  /// Records held: min(records begun since clear, capacity).
  std::size_t size() const { return records_ < capacity_ ? static_cast<std::size_t>(records_) : capacity_; }
  /// Records begun since the last clear (not capped).
  std::uint64_t records() const { return records_; }

  /// Time and tick of the record `back` steps before the newest (0: newest).
  /// Precondition: back < size().
  double time_s(std::size_t back) const { return times_[column(back)]; }
  std::uint64_t tick(std::size_t back) const { return ticks_[column(back)]; }
  /// Robot `robot`'s sample in the record `back` steps before the newest.
  const ReportSample& sample(std::size_t robot, std::size_t back) const {
    return samples_[column(back) * robots_ + robot];
  }

 private:
  std::size_t column(std::size_t back) const {
    return static_cast<std::size_t>((records_ - 1 - back) % capacity_);
  }

  std::size_t robots_ = 0;
  std::size_t capacity_ = 0;
  std::uint64_t records_ = 0;
  std::vector<double> times_;
  std::vector<std::uint64_t> ticks_;
  std::vector<ReportSample> samples_;  // record-major: one row of robots per record
};

}  // namespace cohort::sim
