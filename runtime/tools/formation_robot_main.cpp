// formation_robot: the hand-written formation robot (Balch's mlab-2.0-robot built from
// the runtime) as a robot executable on LCM. See docs/runtime.md.

#include "cohort/runtime/controllers/formation_robot.hpp"
#include "cohort/runtime/lcm/robot_host.hpp"

namespace {

std::unique_ptr<cohort::runtime::Controller> make(std::uint64_t seed, std::string* error) {
  cohort::runtime::FormationRobotConfig config;
  config.noise.seed = seed;
  return cohort::runtime::FormationRobot::create(config, error);
}

}  // namespace

int main(int argc, char** argv) { return cohort::runtime::lcm::robot_main(argc, argv, &make); }
