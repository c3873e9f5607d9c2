#pragma once
/// A run's team key (`mlab run --team-key FILE`, docs/security.md): mlab signs what it
/// commands with it, takes `mlab send`'s requests only signed with it, and gives the
/// file to the robot processes it starts.

#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/lcm/team_key.hpp"

#include <string>

namespace cohort::mlab {

struct TeamKeySetup {
  std::string path;                          ///< The key file, for the robots mlab starts; "" none.
  const runtime::lcm::TeamKey* key = nullptr;  ///< Read from it; null: no key. Outlives the run.
  runtime::lcm::CommandGate::Log log;        ///< Where mlab's first refusals are told.
};

}  // namespace cohort::mlab
