#pragma once
/// Teammates as the robots report themselves: each robot's own pose and speed from its
/// status (COHORT/ROBOT/<id>/STATUS), kept with when it arrived, for a perception
/// producer outside the simulator to give every robot its teammates, as a radio would.

#include "cohort/runtime/exec/clock.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstdint>
#include <map>
#include <string>

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace cohort::body {

class TeammateReports {
 public:
  /// Subscribes on `bus`; takes arrival times off `clock`. Both must outlive it.
  TeammateReports(::lcm::LCM& bus, const runtime::exec::Clock& clock);
  TeammateReports(const TeammateReports&) = delete;
  TeammateReports& operator=(const TeammateReports&) = delete;

  /// Appends to `out.teammates` every robot but `self_id` heard within `max_age_s`,
  /// nearest first (offsets from `out.pose`, which must be filled), as far as the list
  /// takes them.
  void fill(std::int32_t self_id, double max_age_s, runtime::Perception& out) const;
  /// Forgets robot `id` (it died).
  void forget(std::int32_t id) { latest_.erase(id); }
  /// Status messages that failed to decode (dropped).
  std::uint64_t malformed() const { return malformed_; }

 private:
  void on_status(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  struct Report {
    runtime::Pose2 pose;
    double speed_mps = 0.0;
    std::int64_t received_ns = 0;
  };
  const runtime::exec::Clock& clock_;
  std::map<std::int32_t, Report> latest_;
  std::uint64_t malformed_ = 0;
};

}  // namespace cohort::body
