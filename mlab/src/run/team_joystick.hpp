#pragma once
// The joystick of every robot of a run, as the operator holds it for the whole team
// or for one unit, and the TELEOP messages that carry it to robots out there: one per
// unit channel, the unit being the one each robot's current step names (the channel
// a robot's TeamInbox follows).

#include "cohort/lcmt_teleautonomy.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::mlab {

class TeamJoystick {
 public:
  /// `plan` must outlive it.
  explicit TeamJoystick(const Plan& plan);

  /// Robot `robot_id` (a plan id) was sent a step of unit `unit_name`.
  void on_order(std::int32_t robot_id, const std::string& unit_name);
  /// Holds or releases the joystick of the robots a joystick action addresses (its
  /// unit's, or the whole team's; the unit must be the plan's); returns them.
  std::vector<std::int32_t> apply(const OperatorAction& action);
  /// Robot `robot_id`'s joystick (released for an unknown id).
  runtime::Teleautonomy of(std::int32_t robot_id) const;
  /// One message for each unit channel the robots `robot_ids` are on, carrying the
  /// joystick of the one among its robots set last; sent at `utime`.
  std::vector<lcmt_teleautonomy> messages(const std::vector<std::int32_t>& robot_ids, std::int64_t utime) const;
  /// Every robot whose joystick has been set (held or released) so far.
  const std::vector<std::int32_t>& touched() const { return touched_; }

 private:
  const Plan& plan_;
  std::vector<runtime::Teleautonomy> joystick_;  // by plan id
  std::vector<std::string> unit_;                // the unit of each robot's current step
  std::vector<std::uint64_t> set_at_;            // when each was set last (a counter), 0 never
  std::uint64_t sets_ = 0;
  std::vector<std::int32_t> touched_;
};

}  // namespace cohort::mlab
