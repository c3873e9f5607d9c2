#pragma once
// The mac of a signed message (lcmt_signed.mac): HMAC-SHA512-256, libsodium's
// crypto_auth, over the channel, the sender, the counter and the payload, each length-
// prefixed (big-endian) so that no two different tuples hash the same bytes.

#include "cohort/runtime/lcm/team_key.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace cohort::runtime::lcm {

using CommandMac = std::array<std::uint8_t, 32>;

CommandMac command_mac(const TeamKey& key, std::string_view channel, std::string_view sender, std::int64_t counter,
                       std::span<const std::uint8_t> payload);

}  // namespace cohort::runtime::lcm
