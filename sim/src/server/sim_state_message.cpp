#include "cohort/sim/server/sim_state_message.hpp"

#include "cohort/runtime/lcm/convert.hpp"

#include <cmath>
#include <string>

namespace cohort::sim {

void to_message(const WorldState& world, lcmt_sim_state& out) {
  out.utime = static_cast<std::int64_t>(std::llround(world.time_s * 1e6));
  out.sim_time_s = world.time_s;
  out.tick = static_cast<std::int64_t>(world.tick);
  out.num_robots = static_cast<std::int32_t>(world.robots.size());
  out.robots.resize(world.robots.size());
  for (std::size_t i = 0; i < world.robots.size(); ++i) {
    const RobotBody& b = world.robots[i];
    lcmt_sim_robot& r = out.robots[i];
    r.robot_id = b.id;
    runtime::lcm::to_message(b.pose, r.pose);
    r.speed_mps = b.speed_mps;
    r.alive = b.alive;
    r.obstacle_collisions = static_cast<std::int64_t>(b.obstacle_collisions);
    r.robot_collisions = static_cast<std::int64_t>(b.robot_collisions);
    r.fsa_state = b.fsa_state;
    r.fsa_state_name = std::string(b.fsa_state_name.view());
  }
  out.num_objects = static_cast<std::int32_t>(world.objects.size());
  out.objects.resize(world.objects.size());
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    lcmt_sim_object& m = out.objects[i];
    m.id = o.id;
    m.kind = std::string(o.kind.view());
    m.colour = std::string(o.colour.view());
    m.position_m.x = o.position_m.x();
    m.position_m.y = o.position_m.y();
    m.radius_m = o.radius_m;
    m.carried_by = o.carried_by;
    m.inside = o.inside;
  }
}

}  // namespace cohort::sim
