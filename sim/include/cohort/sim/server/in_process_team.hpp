#pragma once
/// In-process mode: one controller per robot stepped inside the simulator's own
/// process, for large teams. Each tick senses every robot, steps every controller on
/// its perception, hands the commands to the world and advances it: the same calls,
/// in the same order, as the lockstep server makes for robot processes, so the same
/// seed gives the same trajectory bit for bit.

#include "cohort/runtime/controller.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <memory>
#include <vector>

namespace cohort::sim {

class InProcessTeam {
 public:
  /// `controllers[i]` drives `simulation.robot_ids()[i]`; both must outlive the team.
  /// Each robot's teammates come from where its controller wants them
  /// (Controller::teammate_source), until the simulation is told otherwise.
  InProcessTeam(Simulation& simulation, std::vector<std::unique_ptr<runtime::Controller>> controllers);

  /// One control tick for the whole team, then the world's advance.
  void tick();
  runtime::Controller& controller(std::size_t i) { return *controllers_[i]; }
  /// The command controller `i` answered the last tick with (its FSA state and
  /// behaviors, for display); a default command before the first tick.
  const runtime::Command& command(std::size_t i) const { return commands_[i]; }

 private:
  Simulation& simulation_;
  std::vector<std::unique_ptr<runtime::Controller>> controllers_;
  runtime::Perception perception_;
  std::vector<runtime::Command> commands_;
};

}  // namespace cohort::sim
