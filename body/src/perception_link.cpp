#include "cohort/body/perception_link.hpp"

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"

#include <lcm/lcm-cpp.hpp>

namespace cohort::body {

bool encode_perception(const runtime::Perception& perception, std::int64_t tick, lcmt_perception& scratch,
                       std::vector<std::uint8_t>& out) {
  runtime::lcm::to_message(perception, scratch);
  scratch.tick = tick;
  const int size = scratch.getEncodedSize();
  out.resize(static_cast<std::size_t>(size));
  if (scratch.encode(out.data(), 0, size) != size) {
    out.clear();
    return false;
  }
  return true;
}

bool decode_command(const ::lcm::ReceiveBuffer* rb, const std::string& channel, lcmt_command& message) {
  if (message.decode(rb->data, 0, rb->data_size) < 0 || !runtime::lcm::refusal(message).empty()) return false;
  const auto name = lcmtypes::parse_robot_channel(channel);
  return name && name->kind == lcmtypes::RobotChannel::command && name->robot_id == message.robot_id;
}

}  // namespace cohort::body
