#pragma once
/// The simulated sensors: turn the world's state into each robot's Perception --
/// obstacles and walls in range, teammates' position reports (late, or lost, as over
/// a real radio), objects by kind and colour, with seeded noise.

#include "cohort/runtime/perception.hpp"
#include "cohort/sim/sensors/report_history.hpp"
#include "cohort/sim/sensors/sensor_config.hpp"
#include "cohort/sim/sensors/spatial_grid.hpp"
#include "cohort/sim/world_state.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace cohort::sim {

class Sensors;

/// Working memory for one `Sensors::sense` call at a time. One per thread that
/// senses; reused, it stops allocating once it has seen the busiest robot's view.
class SenseScratch {
 public:
  /// Reserves room for typical views. Allocates.
  SenseScratch();

 private:
  friend class Sensors;
  struct Obstacle {
    double key_m;              // reported edge distance
    std::uint64_t order;       // circles before walls, then by index
    runtime::ObstacleReading reading;
  };
  struct Teammate {
    bool other_unit;           // unit mates first
    double key_m;              // reported distance
    runtime::TeammateReading reading;
  };
  struct Object {
    double key_m;              // reported edge distance
    runtime::ObjectReading reading;
  };
  std::vector<SpatialGrid::Entry> near_;
  std::vector<std::uint32_t> slots_;
  std::vector<Obstacle> obstacles_;
  std::vector<Teammate> teammates_;
  std::vector<Object> objects_;
};

/// The sensors of every robot in one world.
///
/// Use: construct once with a set-up per robot; each control tick call
/// `update(state)` once, then `sense(state, id, perception)` for each robot with
/// the same state, in any order (or in parallel, each thread with its own
/// SenseScratch). Robots in the state without a set-up are neither sensed nor seen.
///
/// What `sense` fills (all offsets robot-centred and world-aligned, from the robot's
/// true position unless stated):
/// - time_s, robot_id; pose, speed_mps, steer_rad from the robot's body (position and
///   heading with localization noise when configured).
/// - obstacles: every circle obstacle whose edge is within obstacle_range_m (offset to
///   its centre, its radius), and every wall whose nearest point is (offset to that
///   point, radius 0), nearest first by reported edge distance, ties circles before
///   walls, then by index; beyond the list's capacity counted in `dropped()`.
/// - teammates: the latest report that has arrived from each alive robot the rules
///   below select, other than the robot itself: id, offset from the robot's *perceived*
///   position (so pose + offset is the reported position), heading, speed and age_s
///   (now minus the time the report was taken). Unit mates first, then the others;
///   each group nearest first (ties by id).
/// - objects: every object whose edge is within object_range_m that nobody else
///   carries and that is not inside a container: id, kind, colour, offset to its
///   centre, radius; nearest first by reported edge distance (ties by id).
/// - holding_object_id and holding_kind from the robot's body.
/// It never touches `mission` or `teleop` (the server fills those).
///
/// Teammate selection, for a robot with teammate_range_m = R and unit U:
/// - U >= 0: every member of U at any distance (the unit's radio net), plus, when
///   R > 0, every other robot within R.
/// - U = -1, R > 0: every robot within R.
/// - U = -1, R = 0: every robot (the whole team over one radio). This costs O(team)
///   per robot, so O(n^2) a tick: meant for small teams; large teams need units or R.
///
/// Teammate reports: every `update` records each robot's position, heading and speed
/// (the report taken at that time). A report taken at t reaches a robot at
/// t + teammate_delay_s; each report is lost on its way to that robot with
/// probability teammate_drop_rate, decided once per (receiver, sender, report), so the
/// robot keeps the last report it got. A report older than teammate_max_age_s is not
/// given, nor one from a robot that is dead now. A robot dead (or absent) when a report
/// was due sent none: a lossless receiver then has nothing from it until a report taken
/// after its return arrives; a lossy one keeps what it got before, up to the max age.
///
/// Sensed teammates (SensorConfig::teammate_source = sensed) replace the reports for
/// that robot: every alive robot other than itself whose edge is within
/// obstacle_range_m of it now, of any unit, at its current position (offset from the
/// robot's true position, as obstacles are) with position_noise_m, age 0, heading
/// and speed 0 (a range sensor does not see them). Unit mates first, then the others;
/// each group nearest first (ties by id). Delay, loss and max age do not apply.
///
/// Randomness: every draw comes from runtime::Rng seeded from the robot's seed and
/// id (SplitMix64 of seed ^ id), mixed with what is drawn for (the obstacle's index,
/// the teammate and report, the object's id) and the world tick and time. So a
/// perception does not depend on the order robots are sensed in, nor on how often
/// `sense` is called, and the same seed gives the same perceptions bit for bit (on
/// one platform: the Gaussian uses std::log, std::cos and std::sin). A stale
/// teammate report keeps its noise while it is repeated.
///
/// `update` and `sense` never throw and, once warm (the first ticks of a scene of
/// steady size), never allocate.
class Sensors {
 public:
  /// Sets up the sensors; allocates every fixed-size buffer. An invalid set-up (see
  /// `validate`) leaves the sensors refusing to `update` or `sense`, with the
  /// validation message in `config_error()`.
  Sensors(const SensorsConfig& config, std::span<const RobotSensorSetup> robots);

  Sensors(const Sensors&) = delete;
  Sensors& operator=(const Sensors&) = delete;

  /// False when the set-up failed validation.
  bool valid() const { return config_error_.empty(); }
  /// The validation message for an invalid set-up; empty when valid.
  const std::string& config_error() const { return config_error_; }

  /// Once per control tick, before `sense`: indexes the state's robots, obstacles,
  /// walls and objects and records the robots' reports. Obstacles and walls are
  /// re-indexed only when they differ from the last update's (compared each time). A
  /// state whose time is before the last update's (the world was reset) first forgets
  /// every report. Does nothing when invalid.
  void update(const WorldState& state);

  /// Fills `out`'s sensed fields for robot `robot_id` from `state` (the state last
  /// given to `update`). Returns false, leaving `out` untouched, when the set-up is
  /// invalid or the robot has no set-up or is not in the state. Const: any number of
  /// threads may sense at once, each with its own `scratch`.
  bool sense(const WorldState& state, std::int32_t robot_id, runtime::Perception& out,
             SenseScratch& scratch) const;
  /// The same with the sensors' own scratch (one thread at a time).
  bool sense(const WorldState& state, std::int32_t robot_id, runtime::Perception& out) {
    return sense(state, robot_id, out, scratch_);
  }

  /// Switches robot `robot_id`'s teammates to `source` from the next `sense` on (a
  /// robot says which it wants when it is born). False for a robot with no set-up.
  bool set_teammate_source(std::int32_t robot_id, runtime::TeammateSource source);

  /// Robots set up.
  std::size_t robot_count() const { return ids_.size(); }
  /// The configuration of robot `robot_id`, or null when it has none.
  const SensorConfig* config_of(std::int32_t robot_id) const;
  /// Records of the report history: enough for the longest delay (or, with losses, the
  /// longest max age) at update_rate_hz, plus two.
  std::size_t history_capacity() const { return history_.capacity(); }
  /// Updates after which the history no longer reached back as far as some robot's
  /// reports need: `update` was called faster than update_rate_hz. Reports that
  /// would be older are then not given.
  std::uint64_t history_overruns() const { return history_overruns_; }
  /// Calls of `update` since construction.
  std::uint64_t updates() const { return updates_; }

 private:
  static constexpr std::uint32_t kNoSlot = 0xffffffffu;
  std::uint32_t slot_of(std::int32_t robot_id) const;
  // True when the state's obstacles and walls are those obstacle_grid_ was built from.
  bool same_statics(const WorldState& state) const;
  void sense_obstacles(std::size_t slot, const Vec2& own_m, std::uint64_t time_key, runtime::Perception& out,
                       SenseScratch& scratch) const;
  void sense_teammates(const WorldState& state, std::size_t slot, const Vec2& own_m, const Vec2& perceived_m,
                       runtime::Perception& out, SenseScratch& scratch) const;
  void sense_sensed_teammates(const WorldState& state, std::size_t slot, const Vec2& own_m, std::uint64_t time_key,
                              runtime::Perception& out, SenseScratch& scratch) const;
  void sense_objects(const WorldState& state, std::size_t slot, const Vec2& own_m, std::uint64_t time_key,
                     runtime::Perception& out, SenseScratch& scratch) const;

  SensorsConfig config_;
  std::string config_error_;

  // Per robot, by slot (the order of the set-up).
  std::vector<std::int32_t> ids_;
  std::vector<std::int32_t> units_;
  std::vector<SensorConfig> configs_;
  std::vector<std::uint64_t> keys_;                          // SplitMix64(seed ^ id)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> unit_range_;  // into unit_slots_
  std::vector<std::uint32_t> unit_slots_;                    // by unit, then robot id
  std::vector<std::pair<std::int32_t, std::uint32_t>> slot_lookup_;  // (id, slot), by id
  std::vector<std::uint32_t> slot_by_id_;                    // id -> slot or kNoSlot; empty: sparse ids
  std::vector<std::int32_t> state_index_;                    // slot -> index in the last state, or -1

  double required_span_s_ = 0.0;
  ReportHistory history_;
  std::uint64_t history_overruns_ = 0;
  std::uint64_t updates_ = 0;

  SpatialGrid robot_grid_;
  double largest_robot_radius_m_ = 0.0;  // over the robots in robot_grid_
  SpatialGrid obstacle_grid_;  // circle obstacles and walls
  std::vector<CircleObstacle> indexed_obstacles_;  // what obstacle_grid_ holds
  std::vector<WallSegment> indexed_walls_;
  SpatialGrid object_grid_;
  std::vector<std::pair<std::int32_t, std::uint32_t>> object_lookup_;  // (object id, index), by id

  SenseScratch scratch_;
};

}  // namespace cohort::sim
