#pragma once
/// Cooperative coordination (AuRA): every active schema's vector times its gain,
/// summed; the drive then scales the sum by the base speed and clips it to the
/// robot's maximum (report 2.1: "multiplying ... by its gain, then summing and
/// normalizing").

#include "cohort/runtime/geometry.hpp"

#include <string>

namespace cohort::runtime {

struct DriveLimits {
  double base_speed_mps = 5.0;  ///< base_velocity: speed for a unit-length sum.
  double max_speed_mps = 7.0;   ///< max_velocity: the sum is clipped to it.
};

/// base_speed_mps > 0, max_speed_mps > 0.
bool validate(const DriveLimits& limits, std::string* error);

/// Accumulates gain-weighted vectors for one cycle; no allocation.
class CooperativeSum {
 public:
  /// Adds `gain * vector`. Non-finite terms are skipped and counted.
  void add(const Vec2& vector, double gain) {
    const Vec2 term = vector * gain;
    if (!is_finite(term)) {
      ++skipped_;
      return;
    }
    sum_ += term;
  }
  /// The weighted sum itself (before the drive's scaling).
  const Vec2& sum() const { return sum_; }
  /// Terms that were not finite.
  int skipped() const { return skipped_; }
  /// The commanded velocity: base speed times the sum, clipped to the maximum.
  Vec2 velocity(const DriveLimits& limits) const;
  void clear() {
    sum_ = Vec2::Zero();
    skipped_ = 0;
  }

 private:
  Vec2 sum_ = Vec2::Zero();
  int skipped_ = 0;
};

}  // namespace cohort::runtime
