#pragma once
/// Signs command-like messages with the team key (docs/security.md): wraps a message,
/// encoded as it would go out unsigned, in an lcmt_signed for its channel, with this
/// sender's next counter and an HMAC-SHA512-256 (crypto_auth) over channel, sender,
/// counter and message.

#include "cohort/runtime/lcm/team_key.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::runtime::lcm {

/// A sender name unique to this process and call: "role:host:pid:n" (at most 63
/// characters; a long host name is cut).
std::string unique_sender_name(std::string_view role);

class Signer {
 public:
  /// Signs with `key` as `sender` (1 to 63 characters; unique_sender_name gives one).
  Signer(const TeamKey& key, std::string sender);

  /// The encoded lcmt_signed carrying `message` (an encoded message) on `channel`, in
  /// `out` (its storage reused). Counters grow: the wall clock in microseconds, or one
  /// more than the last when the clock has not moved on. False when the message is
  /// too big for an LCM message.
  bool sign(std::string_view channel, std::span<const std::uint8_t> message, std::vector<std::uint8_t>& out);

  const std::string& sender() const { return sender_; }
  /// The counter of the last message signed; 0 before any.
  std::int64_t last_counter() const { return counter_; }

 private:
  TeamKey key_;
  std::string sender_;
  std::int64_t counter_ = 0;
};

}  // namespace cohort::runtime::lcm
