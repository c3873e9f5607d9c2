#include "cohort/body/presence_watch.hpp"

#include "cohort/lcmtypes/channels.hpp"

#include <lcm/lcm-cpp.hpp>

namespace cohort::body {

PresenceWatch::PresenceWatch(::lcm::LCM& bus, PresenceListener& listener) : listener_(listener) {
  bus.subscribe(std::string(lcmtypes::kBirthChannel), &PresenceWatch::on_birth, this);
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::heartbeat)),
                &PresenceWatch::on_heartbeat, this);
  bus.subscribe(std::string(lcmtypes::kDeathChannel), &PresenceWatch::on_death, this);
}

void PresenceWatch::on_birth(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_birth m;
  if (m.decode(rb->data, 0, rb->data_size) < 0 || m.robot_id < 0) return void(++malformed_);
  listener_.on_birth(m);
}

void PresenceWatch::on_heartbeat(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_heartbeat m;
  if (m.decode(rb->data, 0, rb->data_size) < 0 || m.robot_id < 0) return void(++malformed_);
  listener_.on_heartbeat(m);
}

void PresenceWatch::on_death(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_death m;
  if (m.decode(rb->data, 0, rb->data_size) < 0 || m.robot_id < 0) return void(++malformed_);
  listener_.on_death(m);
}

}  // namespace cohort::body
