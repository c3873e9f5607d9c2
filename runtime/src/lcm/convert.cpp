#include "cohort/runtime/lcm/convert.hpp"

#include <algorithm>

namespace cohort::runtime::lcm {
namespace {

void put(const Vec2& v, lcmt_vec2& out) {
  out.x = v.x();
  out.y = v.y();
}
Vec2 get(const lcmt_vec2& v) { return {v.x, v.y}; }

void put_label(const Label& label, std::string& out) { out.assign(label.view()); }

// Enum values arrive as int8; anything out of range is taken as the first value,
// so a message from a newer peer cannot make an invalid enum.
template <typename E>
E enum_from(std::int8_t value, E last) {
  return (value < 0 || value > static_cast<std::int8_t>(last)) ? E{} : static_cast<E>(value);
}

}  // namespace

void to_message(const Pose2& pose, lcmt_pose2& out) {
  put(pose.position_m, out.position_m);
  out.heading_rad = pose.heading_rad;
}

Pose2 from_message(const lcmt_pose2& m) { return {get(m.position_m), m.heading_rad}; }

void to_message(const MissionStep& s, lcmt_mission_step& out) {
  out.num_unit_members = static_cast<std::int32_t>(s.unit_members.size());
  out.unit_members.assign(s.unit_members.begin(), s.unit_members.end());
  out.step_index = s.step_index;
  put_label(s.step_label, out.step_label);
  out.command = static_cast<std::int8_t>(s.command);
  out.has_goal = s.has_goal;
  put(s.goal_m, out.goal_m);
  out.success_radius_m = s.success_radius_m;
  out.formation = static_cast<std::int8_t>(s.formation);
  out.reference = static_cast<std::int8_t>(s.reference);
  put_label(s.technique, out.technique);
  out.speed_mps = s.speed_mps;
  out.timeout_s = s.timeout_s;
}

void from_message(const lcmt_mission_step& m, MissionStep& out) {
  out.unit_members.clear();
  const auto n = static_cast<std::size_t>(std::max(0, std::min<std::int32_t>(m.num_unit_members,
                                                                              static_cast<std::int32_t>(m.unit_members.size()))));
  for (std::size_t i = 0; i < n; ++i) out.unit_members.push_back(m.unit_members[i]);
  out.step_index = m.step_index;
  out.step_label.assign(m.step_label);
  out.command = enum_from(m.command, MissionCommand::quit);
  out.has_goal = m.has_goal;
  out.goal_m = get(m.goal_m);
  out.success_radius_m = m.success_radius_m;
  out.formation = enum_from(m.formation, FormationShape::sweep);
  out.reference = enum_from(m.reference, FormationReference::neighbor);
  out.technique.assign(m.technique);
  out.speed_mps = m.speed_mps;
  out.timeout_s = m.timeout_s;
}

void to_message(const Perception& p, lcmt_perception& out) {
  out.time_s = p.time_s;
  out.robot_id = p.robot_id;
  to_message(p.pose, out.pose);
  out.speed_mps = p.speed_mps;
  out.steer_rad = p.steer_rad;
  out.num_obstacles = static_cast<std::int32_t>(p.obstacles.size());
  out.obstacles.resize(p.obstacles.size());
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    put(p.obstacles[i].offset_m, out.obstacles[i].offset_m);
    out.obstacles[i].radius_m = p.obstacles[i].radius_m;
  }
  out.num_teammates = static_cast<std::int32_t>(p.teammates.size());
  out.teammates.resize(p.teammates.size());
  for (std::size_t i = 0; i < p.teammates.size(); ++i) {
    const auto& t = p.teammates[i];
    auto& o = out.teammates[i];
    o.id = t.id;
    put(t.offset_m, o.offset_m);
    o.heading_rad = t.heading_rad;
    o.speed_mps = t.speed_mps;
    o.age_s = t.age_s;
  }
  out.num_objects = static_cast<std::int32_t>(p.objects.size());
  out.objects.resize(p.objects.size());
  for (std::size_t i = 0; i < p.objects.size(); ++i) {
    const auto& b = p.objects[i];
    auto& o = out.objects[i];
    o.id = b.id;
    put_label(b.kind, o.kind);
    put_label(b.colour, o.colour);
    put(b.offset_m, o.offset_m);
    o.radius_m = b.radius_m;
  }
  out.holding_object_id = p.holding_object_id;
  put_label(p.holding_kind, out.holding_kind);
  to_message(p.mission, out.mission);
  out.teleop_active = p.teleop.active;
  put(p.teleop.vector, out.teleop_vector);
}

void from_message(const lcmt_perception& m, Perception& out) {
  out.time_s = m.time_s;
  out.robot_id = m.robot_id;
  out.pose = from_message(m.pose);
  out.speed_mps = m.speed_mps;
  out.steer_rad = m.steer_rad;
  out.obstacles.clear();
  for (const auto& o : m.obstacles) out.obstacles.push_back({get(o.offset_m), o.radius_m});
  out.teammates.clear();
  for (const auto& t : m.teammates) {
    TeammateReading r;
    r.id = t.id;
    r.offset_m = get(t.offset_m);
    r.heading_rad = t.heading_rad;
    r.speed_mps = t.speed_mps;
    r.age_s = t.age_s;
    out.teammates.push_back(r);
  }
  out.objects.clear();
  for (const auto& o : m.objects) {
    ObjectReading r;
    r.id = o.id;
    r.kind.assign(o.kind);
    r.colour.assign(o.colour);
    r.offset_m = get(o.offset_m);
    r.radius_m = o.radius_m;
    out.objects.push_back(r);
  }
  out.holding_object_id = m.holding_object_id;
  out.holding_kind.assign(m.holding_kind);
  from_message(m.mission, out.mission);
  out.teleop.active = m.teleop_active;
  out.teleop.vector = get(m.teleop_vector);
}

void to_message(const Command& c, std::int32_t robot_id, double perception_time_s, std::int64_t perception_tick,
                lcmt_command& out) {
  out.robot_id = robot_id;
  out.perception_time_s = perception_time_s;
  out.perception_tick = perception_tick;
  out.mode = static_cast<std::int8_t>(c.mode);
  put(c.velocity_mps, out.velocity_mps);
  out.steer_rad = c.steer_rad;
  out.speed_mps = c.speed_mps;
  out.action = static_cast<std::int8_t>(c.action);
  out.action_object_id = c.action_object_id;
  out.fsa_state = c.fsa_state;
  put_label(c.fsa_state_name, out.fsa_state_name);
}

void from_message(const lcmt_command& m, Command& out) {
  out.mode = enum_from(m.mode, CommandMode::steer_speed);
  out.velocity_mps = get(m.velocity_mps);
  out.steer_rad = m.steer_rad;
  out.speed_mps = m.speed_mps;
  out.action = enum_from(m.action, Action::drop);
  out.action_object_id = m.action_object_id;
  out.fsa_state = m.fsa_state;
  out.fsa_state_name.assign(m.fsa_state_name);
}

}  // namespace cohort::runtime::lcm
