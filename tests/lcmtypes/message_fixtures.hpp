#pragma once
// Fully populated messages of every Cohort LCM type (every field set to a value
// that differs from its neighbours and from zero, arrays with several entries), and
// field-by-field comparisons for the tests.

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_loop_stats.hpp"
#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_object.hpp"
#include "cohort/lcmt_operator_action.hpp"
#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmt_obstacle.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_fault_event.hpp"
#include "cohort/lcmt_auth_stats.hpp"
#include "cohort/lcmt_parameter_refusal.hpp"
#include "cohort/lcmt_perception.hpp"
#include "cohort/lcmt_pose2.hpp"
#include "cohort/lcmt_robot_birth.hpp"
#include "cohort/lcmt_robot_death.hpp"
#include "cohort/lcmt_robot_heartbeat.hpp"
#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmt_run_info.hpp"
#include "cohort/lcmt_sim_clock.hpp"
#include "cohort/lcmt_sim_control.hpp"
#include "cohort/lcmt_sim_object.hpp"
#include "cohort/lcmt_sim_robot.hpp"
#include "cohort/lcmt_sim_state.hpp"
#include "cohort/lcmt_teammate.hpp"
#include "cohort/lcmt_teleautonomy.hpp"
#include "cohort/lcmt_signed.hpp"
#include "cohort/lcmt_trait.hpp"
#include "cohort/lcmt_vec2.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::lcmtypes::test {

/// A fully populated message of type `Message`.
template <typename Message>
Message make();

inline lcmt_vec2 vec2(double x, double y) {
  lcmt_vec2 v{};
  v.x = x;
  v.y = y;
  return v;
}

template <>
inline lcmt_vec2 make<lcmt_vec2>() {
  return vec2(12.625, -3.0625);
}

template <>
inline lcmt_pose2 make<lcmt_pose2>() {
  lcmt_pose2 m{};
  m.position_m = vec2(-41.5, 17.25);
  m.heading_rad = 2.75;
  return m;
}

inline lcmt_obstacle obstacle(double x, double y, double r) {
  lcmt_obstacle m{};
  m.offset_m = vec2(x, y);
  m.radius_m = r;
  return m;
}

template <>
inline lcmt_obstacle make<lcmt_obstacle>() {
  return obstacle(3.5, -1.25, 0.75);
}

inline lcmt_teammate teammate(std::int32_t id, double x, double y) {
  lcmt_teammate m{};
  m.id = id;
  m.offset_m = vec2(x, y);
  m.heading_rad = -0.5 * static_cast<double>(id);
  m.speed_mps = 1.5 + static_cast<double>(id);
  m.age_s = 0.125 * static_cast<double>(id);
  return m;
}

template <>
inline lcmt_teammate make<lcmt_teammate>() {
  return teammate(4, 22.0, -8.5);
}

inline lcmt_object object(std::int32_t id, const std::string& kind, const std::string& colour, double x,
                          double y) {
  lcmt_object m{};
  m.id = id;
  m.kind = kind;
  m.colour = colour;
  m.offset_m = vec2(x, y);
  m.radius_m = 0.0625 * static_cast<double>(id);
  return m;
}

template <>
inline lcmt_object make<lcmt_object>() {
  return object(9, "can", "red", -2.5, 6.0);
}

template <>
inline lcmt_loop_stats make<lcmt_loop_stats>() {
  lcmt_loop_stats m{};
  m.rate_hz = 20.0;
  m.cycles = 5'000'000'123LL;  // beyond 32 bits
  m.overruns = 17;
  m.slips = 3;
  m.last_step_us = 412;
  m.max_step_us = 9'876;
  return m;
}

template <>
inline lcmt_robot_birth make<lcmt_robot_birth>() {
  lcmt_robot_birth m{};
  m.utime = 1'700'000'000'123'456LL;
  m.robot_id = 3;
  m.name = "Scout-3";
  m.executable = "/opt/cohort/bin/scouts";
  m.host = "ugv-2.local";
  m.robot_type = "nomad150";
  m.pid = 48'213;
  m.teammate_source = lcmt_robot_birth::TEAMMATES_SENSED;
  return m;
}

template <>
inline lcmt_auth_stats make<lcmt_auth_stats>() {
  lcmt_auth_stats m{};
  m.accepted = 41;
  m.unsigned_refused = 3;
  m.forged = 2;
  m.replayed = 1;
  return m;
}

template <>
inline lcmt_robot_heartbeat make<lcmt_robot_heartbeat>() {
  lcmt_robot_heartbeat m{};
  m.utime = 1'700'000'000'987'654LL;
  m.robot_id = 11;
  m.sequence = 4'294'967'301LL;  // beyond 32 bits
  m.loop = make<lcmt_loop_stats>();
  return m;
}

template <>
inline lcmt_robot_death make<lcmt_robot_death>() {
  lcmt_robot_death m{};
  m.utime = 1'700'000'100'000'001LL;
  m.robot_id = 5;
  m.reason = "fault: steer actuator timeout";
  return m;
}

template <>
inline lcmt_mission_step make<lcmt_mission_step>() {
  lcmt_mission_step m{};
  m.utime = 1'700'000'050'000'002LL;
  m.unit_name = "Scouts";
  m.unit_members = {4, 2, 7, 1};
  m.num_unit_members = static_cast<std::int32_t>(m.unit_members.size());
  m.step_index = 6;
  m.step_label = "2a";
  m.command = lcmt_mission_step::COMMAND_OCCUPY;
  m.has_goal = 1;
  m.goal_m = vec2(250.5, -75.25);
  m.success_radius_m = 5.5;
  m.formation = lcmt_mission_step::FORMATION_WEDGE_LEFT;
  m.reference = lcmt_mission_step::REFERENCE_NEIGHBOR;
  m.technique = "bounding-overwatch";
  m.speed_mps = 2.25;
  m.timeout_s = 90.5;
  m.phase_line = "PL-Bravo";
  m.on_completion = "report";
  return m;
}

template <>
inline lcmt_perception make<lcmt_perception>() {
  lcmt_perception m{};
  m.time_s = 123.456;
  m.tick = 5000000123LL;  // beyond 32 bits
  m.robot_id = 2;
  m.pose = make<lcmt_pose2>();
  m.speed_mps = 1.75;
  m.steer_rad = -0.375;
  m.obstacles = {obstacle(3.5, -1.25, 0.75), obstacle(-10.0, 4.0, 2.5), obstacle(0.5, 0.25, 0.125)};
  m.num_obstacles = static_cast<std::int32_t>(m.obstacles.size());
  m.teammates = {teammate(1, 22.0, -8.5), teammate(3, -5.0, 14.5)};
  m.num_teammates = static_cast<std::int32_t>(m.teammates.size());
  m.objects = {object(9, "can", "red", -2.5, 6.0), object(12, "basket", "blue", 30.0, 1.0)};
  m.num_objects = static_cast<std::int32_t>(m.objects.size());
  m.holding_object_id = 9;
  m.holding_kind = "can";
  m.mission = make<lcmt_mission_step>();
  m.teleop_active = 1;
  m.teleop_vector = vec2(0.6, -0.2);
  return m;
}

template <>
inline lcmt_command make<lcmt_command>() {
  lcmt_command m{};
  m.robot_id = 2;
  m.perception_time_s = 123.456;
  m.perception_tick = 5000000123LL;
  m.mode = lcmt_command::MODE_STEER_SPEED;
  m.velocity_mps = vec2(-0.875, 1.125);
  m.steer_rad = 0.3125;
  m.speed_mps = 4.5;
  m.action = lcmt_command::ACTION_PICK_UP;
  m.action_object_id = 12;
  m.fsa_state = 3;
  m.fsa_state_name = "Pick_up_can";
  return m;
}

template <>
inline lcmt_robot_status make<lcmt_robot_status>() {
  lcmt_robot_status m{};
  m.utime = 1'700'000'060'000'003LL;
  m.robot_id = 8;
  m.pose = make<lcmt_pose2>();
  m.speed_mps = 1.875;
  m.perception_time_s = 93.4;
  m.mission_step_index = 5;
  m.mission_step_label = "2a";
  m.fsa_state = 2;
  m.fsa_state_name = "Advance";
  m.active_behaviors = {"move_to_goal", "avoid_static_obstacle", "maintain_formation"};
  m.active_gains = {0.8, 1.5, 1.0};
  m.num_active_behaviors = static_cast<std::int32_t>(m.active_behaviors.size());
  m.parameter_keys = {"navigation_move_to_goal_gain", "navigation_noise_gain"};
  m.parameter_values = {1.6, 0.1};
  m.num_parameters = static_cast<std::int32_t>(m.parameter_keys.size());
  m.loop = make<lcmt_loop_stats>();
  m.auth = make<lcmt_auth_stats>();
  return m;
}

template <>
inline lcmt_teleautonomy make<lcmt_teleautonomy>() {
  lcmt_teleautonomy m{};
  m.utime = 1'700'000'070'000'004LL;
  m.unit_name = "Scouts";
  m.active = 1;
  m.direction = vec2(0.6, 0.8);
  m.magnitude = 0.75;
  return m;
}

template <>
inline lcmt_parameter_change make<lcmt_parameter_change>() {
  lcmt_parameter_change m{};
  m.utime = 1'700'000'080'000'005LL;
  m.target_robot_id = 6;
  m.kind = lcmt_parameter_change::KIND_SLIDER;
  m.key = "navigation_avoid_robot_gain";
  m.value = 2.5;
  m.slider_title = "Aggressiveness";
  m.slider_position = 0.8125;
  return m;
}

template <>
inline lcmt_sim_control make<lcmt_sim_control>() {
  lcmt_sim_control m{};
  m.utime = 1'700'000'090'000'006LL;
  m.op = lcmt_sim_control::OP_SET_SPEED_FACTOR;
  m.value = 4.0;
  return m;
}

template <>
inline lcmt_sim_clock make<lcmt_sim_clock>() {
  lcmt_sim_clock m{};
  m.sim_time_s = 3600.05;
  m.tick = 72'001;
  m.tick_period_s = 0.05;
  m.speed_factor = 0.5;
  m.paused = 1;
  return m;
}

// Field-by-field equality, arrays element by element.

inline void check_same(const lcmt_vec2& a, const lcmt_vec2& b) {
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
}

inline void check_same(const lcmt_pose2& a, const lcmt_pose2& b) {
  check_same(a.position_m, b.position_m);
  CHECK(a.heading_rad == b.heading_rad);
}

inline void check_same(const lcmt_obstacle& a, const lcmt_obstacle& b) {
  check_same(a.offset_m, b.offset_m);
  CHECK(a.radius_m == b.radius_m);
}

inline void check_same(const lcmt_teammate& a, const lcmt_teammate& b) {
  CHECK(a.id == b.id);
  check_same(a.offset_m, b.offset_m);
  CHECK(a.heading_rad == b.heading_rad);
  CHECK(a.speed_mps == b.speed_mps);
  CHECK(a.age_s == b.age_s);
}

inline void check_same(const lcmt_object& a, const lcmt_object& b) {
  CHECK(a.id == b.id);
  CHECK(a.kind == b.kind);
  CHECK(a.colour == b.colour);
  check_same(a.offset_m, b.offset_m);
  CHECK(a.radius_m == b.radius_m);
}

inline void check_same(const lcmt_loop_stats& a, const lcmt_loop_stats& b) {
  CHECK(a.rate_hz == b.rate_hz);
  CHECK(a.cycles == b.cycles);
  CHECK(a.overruns == b.overruns);
  CHECK(a.slips == b.slips);
  CHECK(a.last_step_us == b.last_step_us);
  CHECK(a.max_step_us == b.max_step_us);
}

inline void check_same(const lcmt_robot_birth& a, const lcmt_robot_birth& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.robot_id == b.robot_id);
  CHECK(a.name == b.name);
  CHECK(a.executable == b.executable);
  CHECK(a.host == b.host);
  CHECK(a.robot_type == b.robot_type);
  CHECK(a.pid == b.pid);
  CHECK(a.teammate_source == b.teammate_source);
}

inline void check_same(const lcmt_robot_heartbeat& a, const lcmt_robot_heartbeat& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.robot_id == b.robot_id);
  CHECK(a.sequence == b.sequence);
  check_same(a.loop, b.loop);
}

inline void check_same(const lcmt_robot_death& a, const lcmt_robot_death& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.robot_id == b.robot_id);
  CHECK(a.reason == b.reason);
}

inline void check_same(const lcmt_mission_step& a, const lcmt_mission_step& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.unit_name == b.unit_name);
  CHECK(a.num_unit_members == b.num_unit_members);
  CHECK(a.unit_members == b.unit_members);
  CHECK(a.step_index == b.step_index);
  CHECK(a.step_label == b.step_label);
  CHECK(a.command == b.command);
  CHECK(a.has_goal == b.has_goal);
  check_same(a.goal_m, b.goal_m);
  CHECK(a.success_radius_m == b.success_radius_m);
  CHECK(a.formation == b.formation);
  CHECK(a.reference == b.reference);
  CHECK(a.technique == b.technique);
  CHECK(a.speed_mps == b.speed_mps);
  CHECK(a.timeout_s == b.timeout_s);
  CHECK(a.phase_line == b.phase_line);
  CHECK(a.on_completion == b.on_completion);
}

template <typename Element>
void check_same_array(const std::vector<Element>& a, const std::vector<Element>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("element " << i);
    check_same(a[i], b[i]);
  }
}

inline void check_same(const lcmt_perception& a, const lcmt_perception& b) {
  CHECK(a.time_s == b.time_s);
  CHECK(a.tick == b.tick);
  CHECK(a.robot_id == b.robot_id);
  check_same(a.pose, b.pose);
  CHECK(a.speed_mps == b.speed_mps);
  CHECK(a.steer_rad == b.steer_rad);
  CHECK(a.num_obstacles == b.num_obstacles);
  check_same_array(a.obstacles, b.obstacles);
  CHECK(a.num_teammates == b.num_teammates);
  check_same_array(a.teammates, b.teammates);
  CHECK(a.num_objects == b.num_objects);
  check_same_array(a.objects, b.objects);
  CHECK(a.holding_object_id == b.holding_object_id);
  CHECK(a.holding_kind == b.holding_kind);
  check_same(a.mission, b.mission);
  CHECK(a.teleop_active == b.teleop_active);
  check_same(a.teleop_vector, b.teleop_vector);
}

inline void check_same(const lcmt_command& a, const lcmt_command& b) {
  CHECK(a.robot_id == b.robot_id);
  CHECK(a.perception_time_s == b.perception_time_s);
  CHECK(a.perception_tick == b.perception_tick);
  CHECK(a.mode == b.mode);
  check_same(a.velocity_mps, b.velocity_mps);
  CHECK(a.steer_rad == b.steer_rad);
  CHECK(a.speed_mps == b.speed_mps);
  CHECK(a.action == b.action);
  CHECK(a.action_object_id == b.action_object_id);
  CHECK(a.fsa_state == b.fsa_state);
  CHECK(a.fsa_state_name == b.fsa_state_name);
}

inline void check_same(const lcmt_robot_status& a, const lcmt_robot_status& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.robot_id == b.robot_id);
  check_same(a.pose, b.pose);
  CHECK(a.speed_mps == b.speed_mps);
  CHECK(a.perception_time_s == b.perception_time_s);
  CHECK(a.mission_step_index == b.mission_step_index);
  CHECK(a.mission_step_label == b.mission_step_label);
  CHECK(a.fsa_state == b.fsa_state);
  CHECK(a.fsa_state_name == b.fsa_state_name);
  CHECK(a.num_active_behaviors == b.num_active_behaviors);
  CHECK(a.active_behaviors == b.active_behaviors);
  CHECK(a.active_gains == b.active_gains);
  CHECK(a.num_parameters == b.num_parameters);
  CHECK(a.parameter_keys == b.parameter_keys);
  CHECK(a.parameter_values == b.parameter_values);
  check_same(a.loop, b.loop);
}

inline void check_same(const lcmt_teleautonomy& a, const lcmt_teleautonomy& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.unit_name == b.unit_name);
  CHECK(a.active == b.active);
  check_same(a.direction, b.direction);
  CHECK(a.magnitude == b.magnitude);
}

inline void check_same(const lcmt_parameter_change& a, const lcmt_parameter_change& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.target_robot_id == b.target_robot_id);
  CHECK(a.kind == b.kind);
  CHECK(a.key == b.key);
  CHECK(a.value == b.value);
  CHECK(a.slider_title == b.slider_title);
  CHECK(a.slider_position == b.slider_position);
}

inline void check_same(const lcmt_sim_control& a, const lcmt_sim_control& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.op == b.op);
  CHECK(a.value == b.value);
}

inline void check_same(const lcmt_sim_clock& a, const lcmt_sim_clock& b) {
  CHECK(a.sim_time_s == b.sim_time_s);
  CHECK(a.tick == b.tick);
  CHECK(a.tick_period_s == b.tick_period_s);
  CHECK(a.speed_factor == b.speed_factor);
  CHECK(a.paused == b.paused);
}

// The console's and the simulator's state messages (decode tests only).

template <>
inline lcmt_mission_progress make<lcmt_mission_progress>() {
  lcmt_mission_progress m{};
  m.utime = 1'700'000'100'000'007LL;
  m.mission_time_s = 12.5;
  m.event = lcmt_mission_progress::EVENT_STEP_DONE;
  m.step_index = 2;
  m.step_label = "scouts MOVETO PP-DELTA1";
  m.robots_arrived = 3;
  m.robots_in_step = 4;
  m.text = "3/4 robots arrived";
  return m;
}

template <>
inline lcmt_run_info make<lcmt_run_info>() {
  lcmt_run_info m{};
  m.utime = 1'700'000'110'000'008LL;
  m.mission_name = "Formation Demo";
  m.script_path = "example_turn";
  m.overlay_path = "example_turn.ovl";
  m.num_robots = 2;
  m.robot_ids = {0, 1};
  m.robot_names = {"scouts-1-1", "scouts-1-2"};
  m.robot_radii_m = {0.5, 0.5};
  m.num_obstacles = 2;
  m.obstacle_centres_m = {vec2(1.0, 2.0), vec2(-3.0, 4.0)};
  m.obstacle_radii_m = {4.0, 10.0};
  m.solid_boundaries = 1;
  m.formation_spacing_m = 50.0;
  m.formation_slop_m = 10.0;
  m.arrival_radius_m = 15.0;
  return m;
}

template <>
inline lcmt_operator_action make<lcmt_operator_action>() {
  lcmt_operator_action m{};
  m.utime = 1'700'000'120'000'009LL;
  m.mission_time_s = 120.0;
  m.text = "joystick 0.0 -1.0";
  m.origin = "script";
  m.accepted = 1;
  m.reason = "";
  m.has_position = 1;
  m.position_m = vec2(5.0, 6.0);
  return m;
}

template <>
inline lcmt_operator_request make<lcmt_operator_request>() {
  lcmt_operator_request m{};
  m.utime = 1'700'000'130'000'010LL;
  m.sender = "mlab send 4242";
  m.text = "continue";
  return m;
}

template <>
inline lcmt_sim_robot make<lcmt_sim_robot>() {
  lcmt_sim_robot m{};
  m.robot_id = 3;
  m.pose = make<lcmt_pose2>();
  m.speed_mps = 4.5;
  m.alive = 1;
  m.obstacle_collisions = 1;
  m.robot_collisions = 2;
  m.fsa_state = 1;
  m.fsa_state_name = "Acquire";
  return m;
}

template <>
inline lcmt_sim_object make<lcmt_sim_object>() {
  lcmt_sim_object m{};
  m.id = 4;
  m.kind = "attractor";
  m.colour = "";
  m.position_m = make<lcmt_vec2>();
  m.radius_m = 0.5;
  m.carried_by = 2;
  m.inside = -1;
  return m;
}

template <>
inline lcmt_sim_state make<lcmt_sim_state>() {
  lcmt_sim_state m{};
  m.utime = 1'700'000'140'000'011LL;
  m.sim_time_s = 30.0;
  m.tick = 300;
  m.num_robots = 2;
  m.robots = {make<lcmt_sim_robot>(), make<lcmt_sim_robot>()};
  m.num_objects = 1;
  m.objects = {make<lcmt_sim_object>()};
  return m;
}

template <>
inline lcmt_trait make<lcmt_trait>() {
  lcmt_trait m{};
  m.name = "Boldness";
  m.position = 0.75;
  m.num_keys = 2;
  m.keys = {"move_to_goal_gain", "avoid_obstacle_gain"};
  return m;
}

template <>
inline lcmt_parameter_refusal make<lcmt_parameter_refusal>() {
  lcmt_parameter_refusal m{};
  m.utime = 1'700'000'150'000'012LL;
  m.robot_id = 2;
  m.change_utime = 1'700'000'149'000'000LL;
  m.change = "param nonsense_gain 1";
  m.reason = "no parameter 'nonsense_gain'";
  return m;
}

template <>
inline lcmt_fault_event make<lcmt_fault_event>() {
  lcmt_fault_event m{};
  m.utime = 1'700'000'160'000'007LL;
  m.mission_time_s = 100.5;
  m.event = lcmt_fault_event::EVENT_CARRIED_OUT;
  m.robot_id = 2;
  m.seed = 42;
  m.text = "robot 2 killed";
  return m;
}

template <>
inline lcmt_signed make<lcmt_signed>() {
  lcmt_signed m{};
  m.sender = "mlab:host:4242:1";
  m.counter = 1'700'000'160'000'013LL;
  for (int i = 0; i < 32; ++i) m.mac[i] = static_cast<std::uint8_t>(7 * i + 1);
  m.payload = {0x10, 0x20, 0x30, 0x40, 0x50, 0x60, 0x70, 0x80, 0x01, 0x02};
  m.payload_size = static_cast<std::int32_t>(m.payload.size());
  return m;
}

/// `message` encoded with its fingerprint, as LCM puts it on the wire.
template <typename Message>
std::vector<std::uint8_t> encode(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  const int written = message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  REQUIRE(written == static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace cohort::lcmtypes::test
