#include "cohort/mlab/run/robot_refusals.hpp"

#include "cohort/lcmt_parameter_refusal.hpp"
#include "cohort/lcmtypes/channels.hpp"

#include <lcm/lcm-cpp.hpp>

namespace cohort::mlab {

RobotRefusals::RobotRefusals(::lcm::LCM& bus) : bus_(bus) {
  subscription_ = bus_.subscribe(std::string(lcmtypes::kParamsRefusedChannel), &RobotRefusals::on_refusal, this);
}

RobotRefusals::~RobotRefusals() {
  if (subscription_ != nullptr) bus_.unsubscribe(subscription_);
}

void RobotRefusals::on_refusal(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_parameter_refusal m;
  if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return;
  OperatorEvent e;
  // The robot writes the change in the operator's words; kept as they came when they do not parse.
  std::string ignored;
  if (!parse_operator_action(m.change, &e.action, &ignored)) e.unparsed_text = m.change;
  e.action.origin = "robot " + std::to_string(m.robot_id);
  e.accepted = false;
  e.reason = "robot " + std::to_string(m.robot_id) + " refused it: " + m.reason;
  refusals_.push_back(std::move(e));
}

void RobotRefusals::poll(double, std::vector<OperatorAction>*) {}

void RobotRefusals::poll_refused(double mission_time_s, std::vector<OperatorEvent>* out) {
  for (auto& e : refusals_) {
    e.time_s = mission_time_s;
    out->push_back(std::move(e));
  }
  refusals_.clear();
}

}  // namespace cohort::mlab
