#pragma once
/// Who is out there: robot executables' births, heartbeats and deaths
/// (COHORT/BIRTH, COHORT/ROBOT/<id>/HEARTBEAT, COHORT/DEATH), decoded once for every
/// part that follows them (the simulator's server, the BodyServer, mlab).

#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_heartbeat.hpp"

#include <cstdint>
#include <string>

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace cohort::body {

/// What a follower of presence hears; every message has a robot id >= 0.
class PresenceListener {
 public:
  virtual ~PresenceListener() = default;
  virtual void on_birth(const lcmt_robot_birth& birth) = 0;
  virtual void on_heartbeat(const lcmt_robot_heartbeat& heartbeat) = 0;
  virtual void on_death(const lcmt_robot_death& death) = 0;
};

class PresenceWatch {
 public:
  /// Subscribes on `bus`; `bus` and `listener` must outlive the watch.
  PresenceWatch(::lcm::LCM& bus, PresenceListener& listener);
  PresenceWatch(const PresenceWatch&) = delete;
  PresenceWatch& operator=(const PresenceWatch&) = delete;

  /// Messages that failed to decode or carried a negative id (dropped).
  std::uint64_t malformed() const { return malformed_; }

 private:
  void on_birth(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_heartbeat(const ::lcm::ReceiveBuffer* rb, const std::string& channel);
  void on_death(const ::lcm::ReceiveBuffer* rb, const std::string& channel);

  PresenceListener& listener_;
  std::uint64_t malformed_ = 0;
};

}  // namespace cohort::body
