#pragma once
/// A State as text for people (nomadctl, the emulator's status): each field in the
/// protocol's unit and in SI.

#include "cohort/hw/nomad/state.hpp"

#include <string>

namespace cohort::hw::nomad {

/// Several lines, each "  field  value (unit) = SI", ending in a newline.
std::string describe_state(const State& state);

}  // namespace cohort::hw::nomad
