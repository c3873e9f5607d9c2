#include "cohort/body/team_inbox.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cmath>

namespace cohort::body {

TeamInbox::TeamInbox(::lcm::LCM& bus, const std::vector<std::int32_t>& robot_ids, MissionSink sink,
                     const runtime::lcm::TeamKey* team_key, runtime::lcm::CommandGate::Log auth_log)
    : sink_(std::move(sink)), gate_(team_key, std::move(auth_log)) {
  for (const auto id : robot_ids) {
    if (id < 0) continue;
    const auto at = static_cast<std::size_t>(id);
    if (slot_of_id_.size() <= at) slot_of_id_.resize(at + 1, -1);
    if (slot_of_id_[at] >= 0) continue;
    slot_of_id_[at] = static_cast<std::int32_t>(slots_.size());
    slots_.emplace_back();
  }
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::mission)), &TeamInbox::on_mission,
                this);
  bus.subscribe(std::string(lcmtypes::team_channel_pattern(lcmtypes::TeamChannel::teleop)), &TeamInbox::on_teleop,
                this);
}

TeamInbox::Slot* TeamInbox::slot(std::int32_t id) {
  if (id < 0 || static_cast<std::size_t>(id) >= slot_of_id_.size() || slot_of_id_[static_cast<std::size_t>(id)] < 0)
    return nullptr;
  return &slots_[static_cast<std::size_t>(slot_of_id_[static_cast<std::size_t>(id)])];
}

const TeamInbox::Slot* TeamInbox::slot(std::int32_t id) const { return const_cast<TeamInbox*>(this)->slot(id); }

bool TeamInbox::admit(const ::lcm::ReceiveBuffer* rb, const std::string& channel,
                      std::span<const std::uint8_t>* message) {
  const bool ok = gate_.admit(channel, {static_cast<const std::uint8_t*>(rb->data), rb->data_size}, message);
  stats_.auth = gate_.counts();
  return ok;
}

// A mission step for one robot: the robot's id is the channel's.
void TeamInbox::on_mission(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
  std::span<const std::uint8_t> message;
  if (!admit(rb, channel, &message)) return;
  const auto name = lcmtypes::parse_robot_channel(channel);
  if (!name || mission_message_.decode(message.data(), 0, static_cast<int>(message.size())) < 0 ||
      !runtime::lcm::refusal(mission_message_).empty()) {
    ++stats_.malformed;
    return;
  }
  Slot* s = slot(name->robot_id);
  if (s == nullptr) {
    ++stats_.unknown_missions;
    return;
  }
  runtime::lcm::from_message(mission_message_, s->step);
  s->has_step = true;
  s->unit = mission_message_.unit_name;
  ++stats_.missions;
  if (sink_) sink_(name->robot_id, s->step);
}

// The joystick of one unit: a unit direction and a magnitude of 0..1, both finite.
void TeamInbox::on_teleop(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
  std::span<const std::uint8_t> message;
  if (!admit(rb, channel, &message)) return;
  lcmt_teleautonomy m;
  const auto name = lcmtypes::parse_team_channel(channel);
  if (!name || m.decode(message.data(), 0, static_cast<int>(message.size())) < 0 || m.unit_name != name->unit_name ||
      !std::isfinite(m.magnitude) || m.magnitude < 0.0 || m.magnitude > 1.0 || !std::isfinite(m.direction.x) ||
      !std::isfinite(m.direction.y)) {
    ++stats_.malformed;
    return;
  }
  runtime::Teleautonomy t;
  t.active = m.active;
  if (m.active) {
    const runtime::Vec2 direction(m.direction.x, m.direction.y);
    const double length = direction.norm();
    t.vector = length > 0.0 ? runtime::Vec2(direction / length * m.magnitude) : runtime::Vec2::Zero();
  }
  teleop_by_unit_.insert_or_assign(m.unit_name, t);
  ++stats_.teleops;
}

const runtime::MissionStep* TeamInbox::mission(std::int32_t id) const {
  const Slot* s = slot(id);
  return s != nullptr && s->has_step ? &s->step : nullptr;
}

runtime::Teleautonomy TeamInbox::teleop(std::int32_t id) const {
  const Slot* s = slot(id);
  if (s == nullptr || !s->has_step) return {};
  const auto it = teleop_by_unit_.find(s->unit);
  return it == teleop_by_unit_.end() ? runtime::Teleautonomy{} : it->second;
}

void TeamInbox::fill(std::int32_t id, runtime::Perception& out) const {
  const runtime::MissionStep* step = mission(id);
  out.mission = step != nullptr ? *step : runtime::MissionStep{};
  out.teleop = teleop(id);
}

}  // namespace cohort::body
