#pragma once
// The perception the control-step benchmarks step on: a robot in the middle of a
// wedge of 11, 50 obstacles and 10 teammates in view, moving to a goal with the
// operator's joystick on.

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/rng.hpp"

namespace cohort::bench {

inline runtime::Perception crowded_perception() {
  using namespace cohort::runtime;
  Perception p;
  Rng rng(99);
  p.robot_id = 5;
  p.pose.position_m = Vec2(1000, 1000);
  for (int i = 0; i < 50; ++i) {
    const double a = rng.uniform(0, 2 * kPi), d = rng.uniform(12, 55);
    p.obstacles.push_back({unit_vector(a) * d, rng.uniform(1, 6)});
  }
  for (int id = 0; id < 11; ++id) {
    if (id == p.robot_id) continue;
    TeammateReading t;
    t.id = id;
    t.offset_m = Vec2(rng.uniform(-80, 80), rng.uniform(-80, 80));
    p.teammates.push_back(t);
  }
  p.mission.step_index = 1;
  p.mission.command = MissionCommand::moveto;
  p.mission.has_goal = true;
  p.mission.goal_m = Vec2(1500, 1200);
  p.mission.formation = FormationShape::wedge;
  for (int id = 0; id < 11; ++id) p.mission.unit_members.push_back(id);
  p.teleop.active = true;
  p.teleop.vector = Vec2(0.2, 0.1);
  return p;
}

}  // namespace cohort::bench
