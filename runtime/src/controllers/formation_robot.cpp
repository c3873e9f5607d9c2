#include "cohort/runtime/controllers/formation_robot.hpp"

#include "cohort/runtime/schemas/teleautonomy.hpp"
#include "cohort/runtime/config_check.hpp"

#include <limits>

namespace cohort::runtime {

namespace {

// What one step fills and drops, shared by the controllers a thread steps: it stays
// in cache while a team is stepped in turn. Nothing in it outlives a step.
struct StepScratch {
  BoundedList<ObstacleReading, kMaxObstacles> near_obstacles;
  BoundedList<std::int32_t, kMaxUnitMembers> members;
};
thread_local StepScratch step_scratch;

}  // namespace

bool validate(const FormationRobotConfig& c, std::string* error) {
  ConfigCheck check("formation_robot", error);
  check.non_negative("detect_obstacle_range_m", c.detect_obstacle_range_m);
  for (const auto* g : {&c.navigation, &c.occupy}) {
    const char* which = g == &c.navigation ? "navigation_" : "occupy_";
    auto gain = [&](const char* name, double v) { check.non_negative(std::string(which) + name + "_gain", v); };
    gain("move_to_goal", g->move_to_goal);
    gain("avoid_obstacle", g->avoid_obstacle);
    gain("avoid_robot", g->avoid_robot);
    gain("formation", g->formation);
    gain("noise", g->noise);
    gain("teleautonomy", g->teleautonomy);
  }
  if (!check.ok()) return false;
  return validate(c.drive, error) && validate(c.avoid_obstacle, error) && validate(c.move_to_goal, error) &&
         validate(c.navigation_avoid_robot, error) && validate(c.occupy_avoid_robot, error) &&
         validate(c.noise, error) && validate(c.formation, 2, error) && validate(c.maintain_formation, error);
}

std::unique_ptr<FormationRobot> FormationRobot::create(const FormationRobotConfig& config, std::string* error) {
  if (!validate(config, error)) return nullptr;
  return std::unique_ptr<FormationRobot>(new FormationRobot(config));
}

FormationRobot::FormationRobot(const FormationRobotConfig& config)
    : config_(config), noise_(config.noise) {
  bind_parameters();
}

void FormationRobot::bind_parameters() {
  constexpr double kBig = 1e6;
  auto& c = config_;
  auto bind = [&](const char* key, double* value, double lo, double hi, const char* units, const char* what) {
    std::string error;
    // Keys are fixed here and the configuration was validated, so binding cannot fail.
    store_.bind({key, value, lo, hi, units, what}, &error);
  };
  bind("base_velocity", &c.drive.base_speed_mps, 1e-6, kBig, "m/s", "speed for a unit-length vector sum");
  bind("max_velocity", &c.drive.max_speed_mps, 1e-6, kBig, "m/s", "the vector sum is clipped to it");
  bind("detect_obs_range", &c.detect_obstacle_range_m, 0, kBig, "m", "obstacles farther (edge) are ignored");
  bind("avoid_obstacle_sphere", &c.avoid_obstacle.sphere_m, 1e-6, kBig, "m", "width of the repulsion zone");
  bind("avoid_obstacle_safety_margin", &c.avoid_obstacle.safety_margin_m, 0, kBig, "m", "infinite repulsion within");
  bind("move_to_goal_success_radius", &c.move_to_goal.success_radius_m, 0, kBig, "m", "goal reached within");
  bind("navigation_success_radius", &c.move_to_goal.success_radius_m, 0, kBig, "m", "alias of move_to_goal_success_radius");
  bind("navigation_move_to_goal_gain", &c.navigation.move_to_goal, 0, kBig, "", "");
  bind("navigation_avoid_obstacle_gain", &c.navigation.avoid_obstacle, 0, kBig, "", "");
  bind("navigation_avoid_robot_gain", &c.navigation.avoid_robot, 0, kBig, "", "");
  bind("navigation_formation_gain", &c.navigation.formation, 0, kBig, "", "");
  bind("navigation_noise_gain", &c.navigation.noise, 0, kBig, "", "");
  bind("navigation_teleautonomy_gain", &c.navigation.teleautonomy, 0, kBig, "", "");
  bind("navigation_avoid_robot_sphere", &c.navigation_avoid_robot.sphere_m, 0, kBig, "m", "");
  bind("navigation_avoid_robot_min_range", &c.navigation_avoid_robot.min_range_m, 0, kBig, "m", "");
  bind("occupy_move_to_goal_gain", &c.occupy.move_to_goal, 0, kBig, "", "");
  bind("occupy_avoid_obstacle_gain", &c.occupy.avoid_obstacle, 0, kBig, "", "");
  bind("occupy_avoid_robot_gain", &c.occupy.avoid_robot, 0, kBig, "", "");
  bind("occupy_noise_gain", &c.occupy.noise, 0, kBig, "", "");
  bind("occupy_avoid_robot_sphere", &c.occupy_avoid_robot.sphere_m, 0, kBig, "m", "");
  bind("occupy_avoid_robot_min_range", &c.occupy_avoid_robot.min_range_m, 0, kBig, "m", "");
  bind("noise_persistence", &c.noise.persistence_cycles, 1, kBig, "cycles", "cycles between new noise directions");
  bind("formation_spacing", &c.formation.spacing_m, 1e-6, kBig, "m", "distance between neighbours");
  bind("formation_slop", &c.formation.slop_m, 1e-6, kBig, "m", "in formation within");
  bind("formation_dead_zone_radius", &c.maintain_formation.dead_zone_radius_m, 0, kBig, "m", "");
  bind("formation_saturation_length", &c.maintain_formation.saturation_length_m, 1e-6, kBig, "m",
       "width of the controlled zone");
  store_.add_validator([this](std::string* error) {
    if (!validate(config_, error)) return false;
    noise_.config().persistence_cycles = config_.noise.persistence_cycles;
    return true;
  });
}

void FormationRobot::step(const Perception& p, Command& command) {
  command = Command{};
  command.mode = CommandMode::velocity;
  sum_.clear();
  const MissionStep& m = p.mission;
  const bool moving = mission::moves_unit(m.command);
  const bool occupying = mission::occupies(m.command);
  if (!moving && !occupying) {
    // STOP, START, QUIT and no step at all: hold still.
    position_ = FormationPosition{};
    return;
  }
  const FormationRobotGains& gains = occupying ? config_.occupy : config_.navigation;
  const Vec2 here = p.pose.position_m;

  // Formation: the step names the shape and the reference; stations by unit order.
  StepScratch& scratch = step_scratch;
  collect_unit_members(p, scratch.members);
  const std::span<const std::int32_t> members(scratch.members.begin(), scratch.members.size());
  if (m.has_goal) {
    const Vec2 centre = unit_mean_position(members, p);
    if (!heading_known_) heading_.reset(direction_of(m.goal_m - centre));
    heading_known_ = true;
    heading_.update(centre, m.goal_m);
  }
  FormationConfig formation = config_.formation;
  formation.shape = m.formation;
  formation.reference = m.reference;
  position_ = detect_formation_position(formation, members, p, heading_.heading_rad());

  auto& near_obstacles = scratch.near_obstacles;
  near_obstacles.clear();
  for (const auto& o : p.obstacles)
    if (o.offset_m.norm() - o.radius_m <= config_.detect_obstacle_range_m) near_obstacles.push_back(o);

  MoveToGoalConfig goal = config_.move_to_goal;
  if (m.success_radius_m > 0.0) goal.success_radius_m = m.success_radius_m;
  if (m.has_goal) sum_.add(move_to_goal(goal, m.goal_m - here), gains.move_to_goal);
  sum_.add(avoid_static_obstacle(config_.avoid_obstacle, {near_obstacles.begin(), near_obstacles.size()}),
           gains.avoid_obstacle);
  const AvoidRobotConfig& robots = occupying ? config_.occupy_avoid_robot : config_.navigation_avoid_robot;
  sum_.add(avoid_robot(robots, {p.teammates.begin(), p.teammates.size()}), gains.avoid_robot);
  sum_.add(maintain_formation(config_.maintain_formation, position_, here), gains.formation);
  sum_.add(noise_.step(), gains.noise);
  sum_.add(teleautonomy(p.teleop), gains.teleautonomy);

  DriveLimits drive = config_.drive;
  if (m.speed_mps > 0.0) drive.base_speed_mps = std::min(m.speed_mps, drive.max_speed_mps);
  command.velocity_mps = sum_.velocity(drive);
  command.speed_mps = command.velocity_mps.norm();
}

}  // namespace cohort::runtime
