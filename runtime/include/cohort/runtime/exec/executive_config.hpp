#pragma once
/// The executive's configuration and its up-front validation.

#include <cstddef>
#include <string>

namespace cohort::runtime::exec {

/// Settings fixed when the executive is built. Check them with `validate` before use.
struct ExecutiveConfig {
  /// Base cycle rate, Hz: finite, > 0 and at most kMaxRateHz. The period is
  /// round(1e9 / rate_hz) ns; every task's rate divides this rate.
  double rate_hz = 10.0;
  /// Size of the task table, reserved at construction so adding tasks never grows it:
  /// 1 ... kMaxTasks.
  std::size_t max_tasks = 16;

  /// Highest base rate accepted, Hz (a 1 us period).
  static constexpr double kMaxRateHz = 1e6;
  /// Largest task table accepted.
  static constexpr std::size_t kMaxTasks = 1024;
};

/// True when `config` is usable. Otherwise false, and `*error` (when not null) names the
/// first bad parameter and its value, e.g. "executive.rate_hz = 0: must be > 0".
bool validate(const ExecutiveConfig& config, std::string* error);

}  // namespace cohort::runtime::exec
