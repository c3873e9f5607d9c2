#pragma once
/// A body a robot executable drives itself (`--hw`, runtime/lcm/robot_hardware.hpp):
/// a BodyServer serving it on the robot's own LCM, in real time, from a thread of its
/// own, while the robot's host runs in the main thread; perceptions and commands go
/// between the two over LCM as they would between two machines. The body's fault is
/// the robot's.

#include "cohort/body/body.hpp"
#include "cohort/body/body_server.hpp"
#include "cohort/runtime/lcm/robot_hardware.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace cohort::runtime::exec {
class SteadyClock;
}

namespace cohort::body {

class HostedBody final : public runtime::lcm::RobotHardware {
 public:
  /// Starts serving `body` for robot `robot_id` (`config.lcm_url` the robot's). Null
  /// with `error` when the server cannot be made.
  static std::unique_ptr<HostedBody> start(std::unique_ptr<Body> body, std::int32_t robot_id,
                                           const BodyServerConfig& config, std::string* error);
  /// Stops the server, which leaves the body in its safe state.
  ~HostedBody() override;
  HostedBody(const HostedBody&) = delete;
  HostedBody& operator=(const HostedBody&) = delete;

  bool faulted(std::string* why) const override { return body_->faulted(why); }
  const Body& body() const { return *body_; }

 private:
  HostedBody() = default;
  std::unique_ptr<Body> body_;
  std::unique_ptr<runtime::exec::SteadyClock> clock_;
  std::unique_ptr<BodyServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace cohort::body
