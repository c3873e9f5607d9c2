// libFuzzer entry point for every LCM message type's way in (all 27): the first byte picks a
// type, the rest is its payload, given with the type's fingerprint in front as it
// arrives off the wire. Decoded, checked (runtime::lcm::refusal) and, where the type
// has one, converted to the runtime's struct and back. Never a crash, a throw, a hang
// or a read outside the buffer; a decoder never claims more bytes than it was given;
// what decodes encodes and decodes again to the same size; a message that passes its
// check converts to values that pass it again. A signed envelope (lcmt_signed) also goes
// through the team key's Verifier: refused as it came (its mac is the fuzzer's), taken
// once its mac is made right (when its sender is one a Signer could have), and refused
// as a replay the second time.

#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"
#include "cohort/runtime/lcm/verifier.hpp"
#include "command_mac.hpp"

#include "cohort/lcmt_auth_stats.hpp"
#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_loop_stats.hpp"
#include "cohort/lcmt_mission_progress.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_object.hpp"
#include "cohort/lcmt_obstacle.hpp"
#include "cohort/lcmt_operator_action.hpp"
#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_fault_event.hpp"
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
#include "cohort/lcmt_signed.hpp"
#include "cohort/lcmt_teammate.hpp"
#include "cohort/lcmt_teleautonomy.hpp"
#include "cohort/lcmt_trait.hpp"
#include "cohort/lcmt_vec2.hpp"

#include <algorithm>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace {

namespace rl = cohort::runtime::lcm;
using namespace cohort;  // the message types

void require(bool condition) {
  if (!condition) __builtin_trap();
}

// The message's own check and conversion, where it has them.
void take(const lcmt_perception& m) {
  if (!rl::refusal(m).empty()) return;
  cohort::runtime::Perception p;
  rl::from_message(m, p);
  lcmt_perception back;
  rl::to_message(p, back);
  require(rl::refusal(back).empty());
}
void take(const lcmt_mission_step& m) {
  if (!rl::refusal(m).empty()) return;
  cohort::runtime::MissionStep s;
  rl::from_message(m, s);
  lcmt_mission_step back;
  rl::to_message(s, back);
  require(rl::refusal(back).empty());
}
void take(const lcmt_command& m) {
  if (!rl::refusal(m).empty()) return;
  cohort::runtime::Command c;
  rl::from_message(m, c);
  lcmt_command back;
  rl::to_message(c, m.robot_id, m.perception_time_s, m.perception_tick, back);
  require(rl::refusal(back).empty());
}
void take(const lcmt_robot_status& m) { (void)rl::refusal(m); }
void take(const lcmt_sim_state& m) { (void)rl::refusal(m); }
std::vector<std::uint8_t> encoded(const lcmt_signed& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  require(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())) == static_cast<int>(bytes.size()));
  return bytes;
}
void take(const lcmt_signed& m) {
  rl::TeamKey key;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(i * 13 + 5);
  rl::Verifier verifier(key, LLONG_MIN);
  const std::string channel = "COHORT/PARAMS";
  std::span<const std::uint8_t> payload;
  const auto as_sent = encoded(m);
  const rl::CommandMac right = rl::command_mac(key, channel, m.sender, m.counter, m.payload);
  const bool mac_right = std::equal(right.begin(), right.end(), m.mac);
  require(mac_right || verifier.open(channel, as_sent, &payload) == rl::Verdict::forged);
  lcmt_signed fixed = m;
  std::copy(right.begin(), right.end(), fixed.mac);
  const auto signed_right = encoded(fixed);
  const bool sender_ok = !m.sender.empty() && m.sender.size() <= 63;
  rl::Verifier fresh(key, LLONG_MIN);
  const rl::Verdict first = fresh.open(channel, signed_right, &payload);
  if (!sender_ok || m.counter == LLONG_MIN) {
    require(first != rl::Verdict::accepted);
    return;
  }
  require(first == rl::Verdict::accepted);
  require(payload.size() == m.payload.size() && std::equal(payload.begin(), payload.end(), m.payload.begin()));
  require(fresh.open(channel, signed_right, &payload) == rl::Verdict::replayed);
  require(fresh.open("COHORT/SIM/CONTROL", signed_right, &payload) == rl::Verdict::forged);
}
template <typename Message>
void take(const Message&) {}

template <typename Message>
void fuzz(const std::uint8_t* payload, std::size_t size) {
  std::vector<std::uint8_t> wire(8 + size);
  const auto hash = static_cast<std::uint64_t>(Message::getHash());
  for (int k = 0; k < 8; ++k) wire[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(hash >> (56 - 8 * k));
  for (std::size_t i = 0; i < size; ++i) wire[8 + i] = payload[i];
  Message m;
  const int used = m.decode(wire.data(), 0, static_cast<int>(wire.size()));
  if (used < 0) return;
  require(used <= static_cast<int>(wire.size()));
  const int encoded_size = m.getEncodedSize();
  std::vector<std::uint8_t> again(static_cast<std::size_t>(encoded_size));
  require(m.encode(again.data(), 0, encoded_size) == encoded_size);
  Message twice;
  require(twice.decode(again.data(), 0, encoded_size) == encoded_size);
  take(m);
}

using Fuzz = void (*)(const std::uint8_t*, std::size_t);
constexpr Fuzz kTypes[] = {
    &fuzz<lcmt_perception>,       &fuzz<lcmt_command>,          &fuzz<lcmt_mission_step>,
    &fuzz<lcmt_robot_status>,     &fuzz<lcmt_sim_state>,        &fuzz<lcmt_robot_birth>,
    &fuzz<lcmt_robot_heartbeat>,  &fuzz<lcmt_robot_death>,      &fuzz<lcmt_teleautonomy>,
    &fuzz<lcmt_parameter_change>, &fuzz<lcmt_sim_control>,      &fuzz<lcmt_sim_clock>,
    &fuzz<lcmt_sim_robot>,        &fuzz<lcmt_mission_progress>, &fuzz<lcmt_run_info>,
    &fuzz<lcmt_operator_action>,  &fuzz<lcmt_operator_request>, &fuzz<lcmt_loop_stats>,
    &fuzz<lcmt_object>,           &fuzz<lcmt_obstacle>,         &fuzz<lcmt_teammate>,
    &fuzz<lcmt_pose2>,            &fuzz<lcmt_vec2>,             &fuzz<lcmt_trait>,
    &fuzz<lcmt_parameter_refusal>, &fuzz<lcmt_fault_event>,      &fuzz<lcmt_auth_stats>,
    &fuzz<lcmt_signed>,           &fuzz<lcmt_sim_object>,
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr std::size_t n = sizeof(kTypes) / sizeof(kTypes[0]);
  kTypes[data[0] % n](data + 1, size - 1);
  return 0;
}
