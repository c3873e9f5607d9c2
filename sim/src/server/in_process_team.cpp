#include "cohort/sim/server/in_process_team.hpp"

namespace cohort::sim {

InProcessTeam::InProcessTeam(Simulation& simulation, std::vector<std::unique_ptr<runtime::Controller>> controllers)
    : simulation_(simulation),
      controllers_(std::move(controllers)),
      perceptions_(controllers_.size()),
      commands_(controllers_.size()) {}

void InProcessTeam::tick() {
  const auto& ids = simulation_.robot_ids();
  // Sense everyone first, then step: every controller sees the same instant, as
  // robot processes in lockstep do.
  for (std::size_t i = 0; i < controllers_.size() && i < ids.size(); ++i) {
    if (!simulation_.sense(ids[i], perceptions_[i])) continue;
    controllers_[i]->step(perceptions_[i], commands_[i]);
    simulation_.set_command(ids[i], commands_[i]);
  }
  simulation_.advance();
}

}  // namespace cohort::sim
