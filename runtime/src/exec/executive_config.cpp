#include "cohort/runtime/exec/executive_config.hpp"

#include <cmath>
#include <utility>

#include "format_number.hpp"

namespace cohort::runtime::exec {

bool validate(const ExecutiveConfig& config, std::string* error) {
  using detail::format_number;
  auto fail = [error](std::string message) {
    if (error != nullptr) *error = std::move(message);
    return false;
  };
  const std::string rate = "executive.rate_hz = " + format_number(config.rate_hz);
  if (!std::isfinite(config.rate_hz)) return fail(rate + ": must be finite");
  if (config.rate_hz <= 0.0) return fail(rate + ": must be > 0");
  if (config.rate_hz > ExecutiveConfig::kMaxRateHz)
    return fail(rate + ": must be at most " + format_number(ExecutiveConfig::kMaxRateHz));

  const std::string tasks = "executive.max_tasks = " + std::to_string(config.max_tasks);
  if (config.max_tasks < 1) return fail(tasks + ": must be at least 1");
  if (config.max_tasks > ExecutiveConfig::kMaxTasks)
    return fail(tasks + ": must be at most " + std::to_string(ExecutiveConfig::kMaxTasks));
  return true;
}

}  // namespace cohort::runtime::exec
