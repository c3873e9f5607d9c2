#include "cohort/runtime/lcm/robot_hardware.hpp"

#include <algorithm>

namespace cohort::runtime::lcm {
namespace {

// Made on first use, so that a driver's registration at static initialisation finds it
// whatever the order the objects start in.
std::vector<HardwareKind>& registry() {
  static std::vector<HardwareKind> kinds;
  return kinds;
}

}  // namespace

bool register_hardware_kind(const HardwareKind& kind) {
  if (kind.open == nullptr || kind.kind.empty() || find_hardware_kind(kind.kind) != nullptr) return false;
  registry().push_back(kind);
  return true;
}

const std::vector<HardwareKind>& hardware_kinds() { return registry(); }

const HardwareKind* find_hardware_kind(std::string_view kind) {
  const auto& kinds = registry();
  const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const HardwareKind& k) { return k.kind == kind; });
  return it == kinds.end() ? nullptr : &*it;
}

}  // namespace cohort::runtime::lcm
