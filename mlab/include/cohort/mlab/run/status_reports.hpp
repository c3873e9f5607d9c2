#pragma once
/// The robots' STATUS reports (COHORT/ROBOT/<id>/STATUS) as what the console shows of
/// each: its FSA state, the behaviors that state runs with their gains, and its
/// parameters.

#include "cohort/lcmt_robot_status.hpp"
#include "cohort/mlab/run/team_view.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace lcm {
class LCM;
class ReceiveBuffer;
class Subscription;
}  // namespace lcm

namespace cohort::mlab {

/// What a status report says, for robot `id` (the plan's id for it).
RobotReport report_of(const lcmt_robot_status& status, std::int32_t id);

/// Every robot's latest status report, heard on a bus from construction on.
class StatusReports {
 public:
  /// Subscribes on `bus`, which must outlive it.
  explicit StatusReports(::lcm::LCM& bus);
  ~StatusReports();
  StatusReports(const StatusReports&) = delete;
  StatusReports& operator=(const StatusReports&) = delete;

  /// Robot `id`'s (by the id its channels carry); `reported` false before its first.
  RobotReport of(std::int32_t id) const;

 private:
  void on_status(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  ::lcm::LCM& bus_;
  ::lcm::Subscription* subscription_ = nullptr;
  std::map<std::int32_t, RobotReport> reports_;
};

}  // namespace cohort::mlab
