#include "cohort/mlab/run/status_reports.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/message_check.hpp"

#include <lcm/lcm-cpp.hpp>

namespace cohort::mlab {

RobotReport report_of(const lcmt_robot_status& m, std::int32_t id) {
  RobotReport r;
  r.id = id;
  r.reported = true;
  r.fsa_state = m.fsa_state_name;
  for (std::size_t i = 0; i < m.active_behaviors.size() && i < m.active_gains.size(); ++i)
    r.behaviors.push_back({m.active_behaviors[i], m.active_gains[i]});
  for (std::size_t i = 0; i < m.parameter_keys.size() && i < m.parameter_values.size(); ++i)
    r.parameters.emplace_back(m.parameter_keys[i], m.parameter_values[i]);
  for (const auto& t : m.traits) r.traits.push_back({t.name, t.position, t.keys});
  r.auth = runtime::lcm::from_message(m.auth);
  return r;
}

StatusReports::StatusReports(::lcm::LCM& bus) : bus_(bus) {
  subscription_ = bus_.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)),
                                 &StatusReports::on_status, this);
}

StatusReports::~StatusReports() { bus_.unsubscribe(subscription_); }

void StatusReports::on_status(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_status m;
  if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || !runtime::lcm::refusal(m).empty()) return;
  reports_[m.robot_id] = report_of(m, m.robot_id);
}

RobotReport StatusReports::of(std::int32_t id) const {
  if (const auto it = reports_.find(id); it != reports_.end()) return it->second;
  RobotReport r;
  r.id = id;
  return r;
}

}  // namespace cohort::mlab
