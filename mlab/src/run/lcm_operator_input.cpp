#include "cohort/mlab/run/lcm_operator_input.hpp"

#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmtypes/channels.hpp"

#include <lcm/lcm-cpp.hpp>

#include <span>

namespace cohort::mlab {

LcmOperatorInput::LcmOperatorInput(::lcm::LCM& bus, bool drive_bus, const runtime::lcm::TeamKey* team_key,
                                   runtime::lcm::CommandGate::Log auth_log)
    : bus_(bus), drive_bus_(drive_bus), gate_(team_key, std::move(auth_log)) {
  subscription_ = bus_.subscribe(std::string(lcmtypes::kOperatorRequestChannel), &LcmOperatorInput::on_request, this);
}

LcmOperatorInput::~LcmOperatorInput() {
  if (subscription_ != nullptr) bus_.unsubscribe(subscription_);
}

void LcmOperatorInput::on_request(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
  std::span<const std::uint8_t> message;
  if (!gate_.admit(channel, {static_cast<const std::uint8_t*>(rb->data), rb->data_size}, &message)) return;
  lcmt_operator_request m;
  if (m.decode(message.data(), 0, static_cast<int>(message.size())) < 0) {
    ++malformed_;
    return;
  }
  ++requests_;
  OperatorAction action;
  std::string error;
  const bool parsed = parse_operator_action(m.text, &action, &error);
  action.origin = "send " + m.sender;
  if (parsed) {
    pending_.push_back(std::move(action));
    return;
  }
  ++malformed_;
  // Refused as the words came: the record carries them as they were sent.
  OperatorEvent e;
  e.action.origin = action.origin;
  e.unparsed_text = m.text.empty() ? "(nothing)" : m.text;
  e.accepted = false;
  e.reason = error;
  refusals_.push_back(std::move(e));
}

void LcmOperatorInput::poll(double mission_time_s, std::vector<OperatorAction>* out) {
  static_cast<void>(mission_time_s);
  if (drive_bus_)
    while (bus_.handleTimeout(0) > 0) {
    }
  for (auto& a : pending_) out->push_back(std::move(a));
  pending_.clear();
}

void LcmOperatorInput::poll_refused(double mission_time_s, std::vector<OperatorEvent>* out) {
  for (auto& r : refusals_) {
    r.time_s = mission_time_s;
    out->push_back(std::move(r));
  }
  refusals_.clear();
}

}  // namespace cohort::mlab
