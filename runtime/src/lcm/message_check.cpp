#include "cohort/runtime/lcm/message_check.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

namespace cohort::runtime::lcm {
namespace {

// Collects the first thing wrong with a message, by field name.
class Check {
 public:
  explicit Check(std::string prefix = "") : prefix_(std::move(prefix)) {}

  Check& finite(std::string_view field, double value) {
    if (why_.empty() && !std::isfinite(value)) fail(field, value, "not a finite number");
    return *this;
  }
  Check& not_negative(std::string_view field, double value) {
    finite(field, value);
    if (why_.empty() && value < 0.0) fail(field, value, "negative");
    return *this;
  }
  Check& vec(std::string_view field, const lcmt_vec2& v) {
    finite(std::string(field) + ".x", v.x);
    return finite(std::string(field) + ".y", v.y);
  }
  Check& in_range(std::string_view field, int value, int first, int last) {
    if (why_.empty() && (value < first || value > last)) {
      std::ostringstream out;
      out << "not in " << first << ".." << last;
      fail(field, value, out.str());
    }
    return *this;
  }
  Check& also(const std::string& inner) {
    if (why_.empty()) why_ = inner;
    return *this;
  }
  const std::string& why() const { return why_; }

 private:
  template <typename Value>
  void fail(std::string_view field, Value value, std::string_view expected) {
    std::ostringstream out;
    out << prefix_ << field << " is " << value << ": " << expected;
    why_ = out.str();
  }

  std::string prefix_;
  std::string why_;
};

std::string indexed(std::string_view list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "].";
}

}  // namespace

std::string refusal(const lcmt_mission_step& m) {
  Check c;
  for (std::size_t i = 0; i < m.unit_members.size(); ++i)
    c.in_range("unit_members[" + std::to_string(i) + "]", m.unit_members[i], 0, kMaxRobotId);
  c.in_range("command", m.command, lcmt_mission_step::COMMAND_NONE, lcmt_mission_step::COMMAND_QUIT)
      .vec("goal_m", m.goal_m)
      .not_negative("success_radius_m", m.success_radius_m)
      .in_range("formation", m.formation, lcmt_mission_step::FORMATION_NONE, lcmt_mission_step::FORMATION_SWEEP)
      .in_range("reference", m.reference, lcmt_mission_step::REFERENCE_UNIT_CENTER,
                lcmt_mission_step::REFERENCE_NEIGHBOR)
      .not_negative("speed_mps", m.speed_mps)
      .finite("timeout_s", m.timeout_s);
  return c.why();
}

std::string refusal(const lcmt_perception& m) {
  Check c;
  c.in_range("robot_id", m.robot_id, 0, kMaxRobotId)
      .not_negative("time_s", m.time_s)
      .not_negative("tick", static_cast<double>(m.tick))
      .vec("pose.position_m", m.pose.position_m)
      .finite("pose.heading_rad", m.pose.heading_rad)
      .finite("speed_mps", m.speed_mps)
      .finite("steer_rad", m.steer_rad);
  for (std::size_t i = 0; i < m.obstacles.size() && c.why().empty(); ++i) {
    Check o(indexed("obstacles", i));
    c.also(o.vec("offset_m", m.obstacles[i].offset_m).not_negative("radius_m", m.obstacles[i].radius_m).why());
  }
  for (std::size_t i = 0; i < m.teammates.size() && c.why().empty(); ++i) {
    const auto& t = m.teammates[i];
    Check o(indexed("teammates", i));
    c.also(o.vec("offset_m", t.offset_m)
               .finite("heading_rad", t.heading_rad)
               .finite("speed_mps", t.speed_mps)
               .not_negative("age_s", t.age_s)
               .why());
  }
  for (std::size_t i = 0; i < m.objects.size() && c.why().empty(); ++i) {
    Check o(indexed("objects", i));
    c.also(o.vec("offset_m", m.objects[i].offset_m).not_negative("radius_m", m.objects[i].radius_m).why());
  }
  const std::string mission = refusal(m.mission);
  if (!mission.empty()) c.also("mission." + mission);
  c.vec("teleop_vector", m.teleop_vector);
  return c.why();
}

std::string refusal(const lcmt_command& m) {
  Check c;
  c.in_range("robot_id", m.robot_id, 0, kMaxRobotId)
      .finite("perception_time_s", m.perception_time_s)
      .not_negative("perception_tick", static_cast<double>(m.perception_tick))
      .in_range("mode", m.mode, lcmt_command::MODE_VELOCITY, lcmt_command::MODE_STEER_SPEED)
      .vec("velocity_mps", m.velocity_mps)
      .finite("steer_rad", m.steer_rad)
      .finite("speed_mps", m.speed_mps)
      .in_range("action", m.action, lcmt_command::ACTION_NONE, lcmt_command::ACTION_DROP);
  return c.why();
}

std::string refusal(const lcmt_robot_status& m) {
  Check c;
  c.in_range("robot_id", m.robot_id, 0, kMaxRobotId)
      .vec("pose.position_m", m.pose.position_m)
      .finite("pose.heading_rad", m.pose.heading_rad)
      .finite("speed_mps", m.speed_mps)
      .finite("perception_time_s", m.perception_time_s);
  for (std::size_t i = 0; i < m.active_gains.size(); ++i)
    c.finite("active_gains[" + std::to_string(i) + "]", m.active_gains[i]);
  for (std::size_t i = 0; i < m.traits.size(); ++i)
    c.finite("traits[" + std::to_string(i) + "].position", m.traits[i].position);
  return c.why();
}

std::string refusal(const lcmt_sim_state& m) {
  Check c;
  c.not_negative("sim_time_s", m.sim_time_s);
  for (std::size_t i = 0; i < m.robots.size() && c.why().empty(); ++i) {
    const auto& r = m.robots[i];
    Check o(indexed("robots", i));
    c.also(o.in_range("robot_id", r.robot_id, 0, kMaxRobotId)
               .vec("pose.position_m", r.pose.position_m)
               .finite("pose.heading_rad", r.pose.heading_rad)
               .finite("speed_mps", r.speed_mps)
               .why());
  }
  for (std::size_t i = 0; i < m.objects.size() && c.why().empty(); ++i) {
    const auto& o = m.objects[i];
    Check e(indexed("objects", i));
    c.also(e.vec("position_m", o.position_m).not_negative("radius_m", o.radius_m).why());
  }
  return c.why();
}

}  // namespace cohort::runtime::lcm
