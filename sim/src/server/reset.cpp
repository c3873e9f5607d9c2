#include "cohort/sim/server/reset.hpp"

namespace cohort::sim {

bool apply_reset(LcmServer& server, const odl::Overlay& overlay, const SimulationConfig& config,
                 std::unique_ptr<Simulation>& simulation, std::string* error) {
  auto fresh = Simulation::create(overlay, config, error);
  if (!fresh) return false;
  for (const auto& lost : server.lost()) fresh->remove_robot(lost.first);
  // The server holds a reference: switch it over before the old run goes.
  server.set_simulation(*fresh);
  simulation = std::move(fresh);
  return true;
}

}  // namespace cohort::sim
