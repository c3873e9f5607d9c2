#pragma once
/// Waiting on several LCM instances at once: a robot's link and its run's LCM, or a
/// simulator's links to every robot and the run's LCM (each udpm port is an instance).

#include "cohort/runtime/exec/task_fn.hpp"

#include <span>

namespace lcm {
class LCM;
}

namespace cohort::runtime::lcm {

/// Waits up to `timeout_ms` (0: not at all) for a message on any of `buses`, then
/// handles every message waiting on each of them, calling `after` (when not empty)
/// after each one. Returns how many it handled, -1 when waiting failed (a signal is
/// not a failure: 0). The same instance twice in `buses` is waited on and handled once.
int handle_any(std::span<::lcm::LCM* const> buses, int timeout_ms, exec::TaskFn after = {});

}  // namespace cohort::runtime::lcm
