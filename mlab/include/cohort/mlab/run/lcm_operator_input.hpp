#pragma once
/// Operator actions from outside the run: `mlab send` publishes each on
/// COHORT/MLAB/SEND (lcmt_operator_request), and a run that listens (`mlab run
/// --listen`) takes them here. Each action's origin is "send <sender>", so the run's
/// record of it (COHORT/MLAB/OPERATOR) answers its sender. Requests whose words do
/// not parse come out of poll_refused (the run logs and answers them too).

#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/mlab/run/operator_input.hpp"
#include "cohort/runtime/lcm/command_gate.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace lcm {
class LCM;
class ReceiveBuffer;
class Subscription;
}  // namespace lcm

namespace cohort::mlab {

class LcmOperatorInput final : public OperatorInput {
 public:
  /// Subscribes on `bus` (which must outlive it). With `drive_bus` each poll
  /// handles what has arrived on it (a bus of its own, as in process); otherwise the
  /// run's own handling of the bus delivers the requests. With `team_key` (null: none;
  /// must outlive it) only requests signed with it are taken (docs/security.md): the
  /// others are counted (auth()) and the first few told to `auth_log`, and get no answer.
  LcmOperatorInput(::lcm::LCM& bus, bool drive_bus, const runtime::lcm::TeamKey* team_key = nullptr,
                   runtime::lcm::CommandGate::Log auth_log = {});
  ~LcmOperatorInput() override;
  LcmOperatorInput(const LcmOperatorInput&) = delete;
  LcmOperatorInput& operator=(const LcmOperatorInput&) = delete;

  void poll(double mission_time_s, std::vector<OperatorAction>* out) override;
  void poll_refused(double mission_time_s, std::vector<OperatorEvent>* out) override;
  /// Requests taken, and those that did not decode or parse.
  std::uint64_t requests() const { return requests_; }
  std::uint64_t malformed() const { return malformed_; }
  const runtime::lcm::AuthCounts& auth() const { return gate_.counts(); }

 private:
  void on_request(const ::lcm::ReceiveBuffer* rb, const std::string& channel);

  ::lcm::LCM& bus_;
  bool drive_bus_;
  ::lcm::Subscription* subscription_ = nullptr;
  runtime::lcm::CommandGate gate_;
  std::vector<OperatorAction> pending_;
  std::vector<OperatorEvent> refusals_;
  std::uint64_t requests_ = 0, malformed_ = 0;
};

}  // namespace cohort::mlab
