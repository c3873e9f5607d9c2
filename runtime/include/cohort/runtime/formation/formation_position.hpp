#pragma once
/// detect-formation-position (report, section 2): the perceptual schema that finds
/// where a robot should be in its unit's formation, by unit-center, leader or
/// neighbor reference.

#include "cohort/runtime/bounded_list.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace cohort::runtime {

struct FormationConfig {
  FormationShape shape = FormationShape::wedge;
  FormationReference reference = FormationReference::unit_center;
  double spacing_m = 50.0;  ///< Balch's formation robot (mlab-2.0-robot).
  double slop_m = 10.0;     ///< "In formation" when within this of the station.
};

/// Checks spacing and slop (> 0) and that `unit_size` suits the shape.
bool validate(const FormationConfig& config, std::size_t unit_size, std::string* error);

/// Where a robot should be, and what its station hangs off.
struct FormationPosition {
  /// False when the robot keeps no station: no formation, the robot is not a member,
  /// it is the leader (leader reference) or the head of the neighbor chain, or its
  /// reference robot is not in view. Then maintain-formation contributes nothing.
  bool has_station = false;
  std::size_t index = 0;                 ///< Own place in the unit's order.
  Vec2 station_m = Vec2::Zero();         ///< Fpos, world frame.
  double heading_rad = 0.0;              ///< Fdir, world frame.
  Vec2 reference_m = Vec2::Zero();       ///< Unit centre, leader or neighbour position.
  std::size_t members_seen = 0;          ///< Members whose position was known (self included).
};

/// The robots of the unit in station order: the mission step's members when it
/// names any, otherwise this robot and every teammate in view, by ascending id (the
/// original chose stations by robot id).
void collect_unit_members(const Perception& perception, BoundedList<std::int32_t, kMaxUnitMembers>& members);

/// Mean position (world) of the members in view, this robot included.
/// Returns the robot's own position when it sees no member.
Vec2 unit_mean_position(std::span<const std::int32_t> members, const Perception& perception);

/// detect-formation-position. `members` lists the unit in station order and must
/// include the robot; `heading_rad` is the formation's direction of travel (see
/// FormationHeading). Unit-center reference: the centre is estimated from the
/// members in view as mean(p_j - R o_j), which equals the plain mean of positions
/// when all are in view and stays unbiased when some are not. Neighbor reference:
/// member i keeps station on member i-1. Never allocates; finite for any input.
FormationPosition detect_formation_position(const FormationConfig& config, std::span<const std::int32_t> members,
                                            const Perception& perception, double heading_rad);

/// True when the robot is within the formation's slop of its station (or keeps none).
bool in_formation(const FormationConfig& config, const FormationPosition& position, const Vec2& robot_m);

/// The formation's heading: the direction of travel from the unit toward its goal,
/// held when the unit is (nearly) at the goal, so a formation does not spin there.
class FormationHeading {
 public:
  explicit FormationHeading(double initial_rad = 0.0) : heading_rad_(initial_rad) {}
  /// Direction from `from_m` to `goal_m`; unchanged when they are closer than
  /// `hold_distance_m`.
  double update(const Vec2& from_m, const Vec2& goal_m, double hold_distance_m = 1e-3);
  double heading_rad() const { return heading_rad_; }
  void reset(double heading_rad) { heading_rad_ = heading_rad; }

 private:
  double heading_rad_;
};

}  // namespace cohort::runtime
