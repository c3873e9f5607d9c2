#pragma once
/// One simulated run: the world, the sensors, the mission step each robot is on, the
/// record of what happened, and the measures of how it went (arrivals, formation
/// error, collisions, a trajectory hash). The simulation server drives it over LCM;
/// in-process mode drives it with controllers in the same process. Both call it the
/// same way, so the same seed gives the same trajectory either way.

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/odl/overlay.hpp"
#include "cohort/render/run_record.hpp"
#include "cohort/sim/sensors/sensor_config.hpp"
#include "cohort/sim/world/obstacle_field.hpp"
#include "cohort/sim/world/robot_spec.hpp"
#include "cohort/sim/world/world.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::sim {

class Sensors;

struct SimulationConfig {
  WorldConfig world;                      ///< Physics at 20 Hz by default.
  double control_rate_hz = 10.0;          ///< Perception/command ticks; physics rate must be a multiple.
  SensorConfig sensor;                    ///< The same for every robot; its seed is mixed with each id.
  std::vector<RobotSpec> robots;          ///< Ids, vehicles, start poses.
  /// The unit of each robot (same order as `robots`): unit mates hear each other's
  /// position reports at any range, everyone else within the sensor range. Empty:
  /// one unit for all (fine for small teams; large teams need units).
  std::vector<std::int32_t> robot_units;
  std::optional<ObstacleFieldSpec> obstacle_field;  ///< The random field (CMDL SET ... CREATE-OBSTACLES).
  runtime::MissionStep mission;           ///< The step every robot starts on (unit members filled by the caller).
  double arrival_radius_m = 0.0;          ///< A robot has arrived within this of the goal; 0: derived.
  runtime::FormationConfig formation;     ///< Spacing and slop the formation error is measured with.
  std::string mission_name;               ///< For the picture's title.
  std::uint64_t record_every_ticks = 5;   ///< Trail sampling, in control ticks.
};

/// What the run measured so far.
struct SimulationMetrics {
  double time_s = 0.0;
  std::uint64_t ticks = 0;
  std::size_t robots_alive = 0;
  std::size_t robots_arrived = 0;           ///< Alive robots within the arrival radius of the goal.
  double first_all_arrived_s = -1.0;        ///< When every alive robot first was; -1 not yet.
  double mean_formation_error_m = 0.0;      ///< Mean |station - position| over robot-ticks with a station.
  double max_formation_error_m = 0.0;
  std::uint64_t formation_samples = 0;
  /// Robot-ticks with a station farther from it than the formation's slop: the share
  /// of time out of formation is this over formation_samples.
  std::uint64_t out_of_formation_samples = 0;
  std::uint64_t robot_collisions = 0;
  std::uint64_t obstacle_collisions = 0;
  std::uint64_t trajectory_hash = 0;        ///< FNV-1a over the world hash after every tick.
};

class Simulation {
 public:
  /// Builds the world from `overlay`, adds the obstacle field and the robots, sets up
  /// the sensors. Refuses (nullptr, with a message) what does not fit together: a
  /// physics rate that is not a whole multiple of the control rate, a robot placed on
  /// an obstacle, invalid sensor settings...
  static std::unique_ptr<Simulation> create(const odl::Overlay& overlay, const SimulationConfig& config,
                                            std::string* error);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// The robots' ids in the order they were configured.
  const std::vector<std::int32_t>& robot_ids() const { return ids_; }
  bool alive(std::int32_t id) const;

  /// Fills `out` with what robot `id` perceives now, its mission step and the
  /// operator's input. False for an unknown or dead robot.
  bool sense(std::int32_t id, runtime::Perception& out);
  /// The command the robot acts on until the next one (latched).
  void set_command(std::int32_t id, const runtime::Command& command);
  /// Sets the mission step of one robot (from the console, or the server's own).
  void set_mission(std::int32_t id, const runtime::MissionStep& step);
  /// Sets the operator's joystick in every robot's perceptions from the next sense on.
  void set_teleautonomy(const runtime::Teleautonomy& input);
  /// Sets the joystick in robot `id`'s perceptions only (a unit's joystick); an
  /// unknown id is ignored.
  void set_teleautonomy(std::int32_t id, const runtime::Teleautonomy& input);
  /// Where robot `id`'s teammates come from from the next sense on (see
  /// SensorConfig::teammate_source); an unknown id is ignored.
  void set_teammate_source(std::int32_t id, runtime::TeammateSource source);
  /// Where robot `id`'s teammates come from now; reported for an unknown id.
  runtime::TeammateSource teammate_source(std::int32_t id) const;
  /// Takes a robot out of the run (its process died or was lost).
  void remove_robot(std::int32_t id);

  /// One control period: the physics steps, then sensors, record and measures.
  void advance();

  const WorldState& state() const;
  const SimulationMetrics& metrics() const { return metrics_; }
  const render::RunRecord& record() const { return record_; }
  /// The name robot `id` has in the picture's legend.
  void set_robot_name(std::int32_t id, std::string_view name) { record_.set_robot_name(id, name); }
  /// Closes the record with the final state (call once, at the end).
  void finish();
  const World& world() const { return *world_; }
  double control_period_s() const { return 1.0 / config_.control_rate_hz; }

 private:
  Simulation() = default;
  void measure();
  /// Position of robot `id` in `ids_` (and WorldState::robots), or -1.
  std::int32_t position_of(std::int32_t id) const;

  SimulationConfig config_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Sensors> sensors_;
  std::vector<std::int32_t> ids_;
  std::vector<runtime::MissionStep> missions_;  // by position in ids_
  std::vector<runtime::Teleautonomy> teleop_;  // by position in ids_
  render::RunRecord record_;
  SimulationMetrics metrics_;
  double formation_error_sum_m_ = 0.0;
  int physics_steps_per_tick_ = 2;
  std::vector<std::int32_t> index_of_id_;  // robot id -> index in WorldState::robots
  runtime::Perception truth_;  // scratch for measuring formation error
};

}  // namespace cohort::sim
