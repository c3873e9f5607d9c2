#pragma once
/// The formation robot: Balch's 1995 MissionLab robot (mlab-2.0-robot) built from
/// the runtime. It moves to the mission step's goal in the step's formation while
/// avoiding obstacles and teammates, with noise and the operator's joystick, all
/// summed by cooperative coordination. It answers to the original's parameter keys.

#include "cohort/runtime/aura/cooperative.hpp"
#include "cohort/runtime/controller.hpp"
#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/schemas/avoid_robot.hpp"
#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"
#include "cohort/runtime/schemas/maintain_formation.hpp"
#include "cohort/runtime/schemas/move_to_goal.hpp"
#include "cohort/runtime/schemas/noise.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace cohort::runtime {

/// Gains of one assemblage (navigation while moving, occupy while holding a point).
struct FormationRobotGains {
  double move_to_goal = 0.8;
  double avoid_obstacle = 1.5;
  double avoid_robot = 2.0;
  double formation = 1.0;
  double noise = 0.1;
  double teleautonomy = 1.0;
};

/// Defaults are Balch's formation robot's (missionlab-notes.md), distances in metres.
struct FormationRobotConfig {
  DriveLimits drive;                    ///< base_velocity 5, max_velocity 7.
  double detect_obstacle_range_m = 30;  ///< detect_obs_range: obstacles beyond (edge) are ignored.
  AvoidStaticObstacleConfig avoid_obstacle{30.0, 5.0, false};
  MoveToGoalConfig move_to_goal;        ///< success radius 5.
  AvoidRobotConfig navigation_avoid_robot;  ///< sphere 30, min range 15.
  AvoidRobotConfig occupy_avoid_robot;
  NoiseConfig noise{6.0, 1};
  FormationConfig formation;            ///< spacing 50, slop 10; shape and reference come from the mission step.
  MaintainFormationConfig maintain_formation;  ///< dead zone 5, saturation 20.
  FormationRobotGains navigation;
  FormationRobotGains occupy{1.0, 1.5, 2.0, 0.0, 0.1, 1.0};
};

/// Checks every part; the message names the parameter and its value.
bool validate(const FormationRobotConfig& config, std::string* error);

class FormationRobot final : public Controller {
 public:
  /// Refuses (nullptr, with a message) an invalid configuration.
  static std::unique_ptr<FormationRobot> create(const FormationRobotConfig& config, std::string* error);

  void step(const Perception& perception, Command& command) override;
  ParameterStore& parameters() override { return store_; }
  std::string_view name() const override { return "formation_robot"; }

  const FormationRobotConfig& config() const { return config_; }
  /// Where the last step put the robot's station (for display and tests).
  const FormationPosition& formation_position() const { return position_; }
  /// The weighted sum of the last step, before the drive's scaling.
  const Vec2& last_sum() const { return sum_.sum(); }

 private:
  explicit FormationRobot(const FormationRobotConfig& config);
  void bind_parameters();

  FormationRobotConfig config_;
  ParameterStore store_;
  Noise noise_;
  FormationHeading heading_;
  bool heading_known_ = false;
  FormationPosition position_;
  CooperativeSum sum_;
  // The lists a step fills and drops (obstacles in range, the unit's members) are not
  // kept here but in scratch shared by the controllers of a thread: 3.3 KB less per
  // robot, which a team of thousands stepped in turn would stream through the cache.
};

}  // namespace cohort::runtime
