#pragma once
/// The two halves of the robot link every perception producer shares: a perception
/// encoded for COHORT/ROBOT/<id>/PERCEPTION, and a command taken off
/// COHORT/ROBOT/<id>/COMMAND.

#include "cohort/runtime/perception.hpp"

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_perception.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace lcm {
class ReceiveBuffer;
}

namespace cohort::body {

/// Encodes `perception`, the sender's tick `tick` (>= 0; the same when it is sent
/// again), into `out` through `scratch` (both keep their storage, so a steady stream
/// does not allocate). False, with `out` empty, when it does not encode.
bool encode_perception(const runtime::Perception& perception, std::int64_t tick, lcmt_perception& scratch,
                       std::vector<std::uint8_t>& out);

/// Decodes a command into `message`. False when it does not decode, a value in it is
/// out of range (runtime::lcm::refusal), or the robot id it carries is not the one
/// its channel names.
bool decode_command(const ::lcm::ReceiveBuffer* rb, const std::string& channel, lcmt_command& message);

}  // namespace cohort::body
