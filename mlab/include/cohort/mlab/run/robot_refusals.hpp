#pragma once
/// The parameter changes robots out there refuse (a key they do not have, a value
/// out of its range, a trait they do not have): each robot says so on
/// COHORT/PARAMS/REFUSED (lcmt_parameter_refusal), and the run takes it here as a
/// refused operator event, which it prints, records in its log and shows on the web
/// console like a refusal of its own (docs/operator.md).

#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/mlab/run/operator_input.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace lcm {
class LCM;
class ReceiveBuffer;
class Subscription;
}  // namespace lcm

namespace cohort::mlab {

class RobotRefusals final : public OperatorInput {
 public:
  /// Subscribes on `bus` (which must outlive it); the run's own handling of the bus
  /// delivers the refusals.
  explicit RobotRefusals(::lcm::LCM& bus);
  ~RobotRefusals() override;
  RobotRefusals(const RobotRefusals&) = delete;
  RobotRefusals& operator=(const RobotRefusals&) = delete;

  /// Gives no actions: refusals only.
  void poll(double mission_time_s, std::vector<OperatorAction>* out) override;
  /// Each refusal heard since the last poll, as a refused event: the change's
  /// words, origin "robot <id>", the robot's reason.
  void poll_refused(double mission_time_s, std::vector<OperatorEvent>* out) override;

 private:
  void on_refusal(const ::lcm::ReceiveBuffer* rb, const std::string& channel);

  ::lcm::LCM& bus_;
  ::lcm::Subscription* subscription_ = nullptr;
  std::vector<OperatorEvent> refusals_;
};

}  // namespace cohort::mlab
