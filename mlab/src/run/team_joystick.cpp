#include "team_joystick.hpp"

#include <algorithm>
#include <map>

namespace cohort::mlab {

TeamJoystick::TeamJoystick(const Plan& plan)
    : plan_(plan), joystick_(plan.robots.size()), unit_(plan.robots.size()), set_at_(plan.robots.size(), 0) {
  // Before its first step a robot is on the channel of its top-level unit.
  for (const auto& u : plan.units) {
    if (u.parent) continue;
    for (const auto id : u.members)
      if (unit_[static_cast<std::size_t>(id)].empty()) unit_[static_cast<std::size_t>(id)] = u.name;
  }
}

void TeamJoystick::on_order(std::int32_t robot_id, const std::string& unit_name) {
  if (robot_id >= 0 && static_cast<std::size_t>(robot_id) < unit_.size())
    unit_[static_cast<std::size_t>(robot_id)] = unit_name;
}

std::vector<std::int32_t> TeamJoystick::apply(const OperatorAction& action) {
  std::vector<std::int32_t> ids;
  if (!action.unit.empty()) {
    if (const auto u = plan_.find_unit(action.unit)) ids = plan_.units[*u].members;
  } else {
    for (const auto& r : plan_.robots) ids.push_back(r.id);
  }
  runtime::Teleautonomy t;
  t.active = action.verb == OperatorVerb::joystick;
  if (t.active) t.vector = action.push;
  ++sets_;
  for (const auto id : ids) {
    const auto k = static_cast<std::size_t>(id);
    joystick_[k] = t;
    set_at_[k] = sets_;
    if (std::find(touched_.begin(), touched_.end(), id) == touched_.end()) touched_.push_back(id);
  }
  return ids;
}

runtime::Teleautonomy TeamJoystick::of(std::int32_t robot_id) const {
  if (robot_id < 0 || static_cast<std::size_t>(robot_id) >= joystick_.size()) return {};
  return joystick_[static_cast<std::size_t>(robot_id)];
}

std::vector<lcmt_teleautonomy> TeamJoystick::messages(const std::vector<std::int32_t>& robot_ids,
                                                      std::int64_t utime) const {
  // By unit: the robot set last.
  std::map<std::string, std::int32_t> latest;
  for (const auto id : robot_ids) {
    if (id < 0 || static_cast<std::size_t>(id) >= unit_.size()) continue;
    const auto k = static_cast<std::size_t>(id);
    if (unit_[k].empty()) continue;
    auto [it, fresh] = latest.emplace(unit_[k], id);
    if (!fresh && set_at_[k] > set_at_[static_cast<std::size_t>(it->second)]) it->second = id;
  }
  std::vector<lcmt_teleautonomy> out;
  for (const auto& [unit, id] : latest) {
    const runtime::Teleautonomy& t = joystick_[static_cast<std::size_t>(id)];
    lcmt_teleautonomy m{};
    m.utime = utime;
    m.unit_name = unit;
    m.active = t.active;
    const double length = t.vector.norm();
    m.magnitude = t.active ? std::min(length, 1.0) : 0.0;
    const runtime::Vec2 direction = t.active && length > 0.0 ? runtime::Vec2(t.vector / length) : runtime::Vec2::Zero();
    m.direction.x = direction.x();
    m.direction.y = direction.y();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace cohort::mlab
