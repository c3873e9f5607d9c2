#include "cohort/sim/server/in_process_team.hpp"

namespace cohort::sim {

InProcessTeam::InProcessTeam(Simulation& simulation, std::vector<std::unique_ptr<runtime::Controller>> controllers)
    : simulation_(simulation),
      controllers_(std::move(controllers)),
      commands_(controllers_.size()) {
  // Each controller's teammates from where its configuration wants them.
  const auto& ids = simulation_.robot_ids();
  for (std::size_t i = 0; i < controllers_.size() && i < ids.size(); ++i)
    simulation_.set_teammate_source(ids[i], controllers_[i]->teammate_source());
}

void InProcessTeam::tick() {
  const auto& ids = simulation_.robot_ids();
  // The world does not move until advance(), so sensing and stepping robot by robot
  // gives every controller the same instant, as robot processes in lockstep see it;
  // one perception (12 KB) is reused, which keeps a large team in cache.
  for (std::size_t i = 0; i < controllers_.size() && i < ids.size(); ++i) {
    if (!simulation_.sense(ids[i], perception_)) continue;
    controllers_[i]->step(perception_, commands_[i]);
    simulation_.set_command(ids[i], commands_[i]);
  }
  simulation_.advance();
}

}  // namespace cohort::sim
