#pragma once
/// Checks what a receiver with the team key takes (docs/security.md): an lcmt_signed
/// whose mac is the key's over the channel it came on, from a sender whose counter is
/// above the last one taken from it on that channel.

#include "cohort/runtime/lcm/team_key.hpp"

#include "cohort/lcmt_signed.hpp"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>

namespace cohort::runtime::lcm {

/// What a Verifier made of a message.
enum class Verdict {
  accepted,    ///< signed with the key, counter new: the payload is the message
  not_signed,  ///< no lcmt_signed (another type's fingerprint, or too short for one)
  forged,      ///< an lcmt_signed with a wrong mac, a damaged envelope or no sender
  replayed,    ///< signed with the key, but its counter is not new
};

/// "accepted", "unsigned", "forged", "replayed".
std::string_view verdict_name(Verdict verdict);

class Verifier {
 public:
  /// Seconds a sender's clock may be behind the receiver's: a sender the verifier has
  /// not heard from yet is taken from a counter above its creation time less this.
  static constexpr double kClockSkewAllowance_s = 60.0;
  /// Senders remembered per channel and sender; when more come, the one with the
  /// lowest counter is forgotten and the floor raised to its counter.
  static constexpr std::size_t kMaxSenders = 1024;

  /// Checks with `key`; senders not heard yet must be above the wall clock now less
  /// kClockSkewAllowance_s.
  explicit Verifier(const TeamKey& key);
  /// The same with the floor given: counters at or below `floor_counter` are refused
  /// from senders not heard yet (for tests).
  Verifier(const TeamKey& key, std::int64_t floor_counter);

  /// Opens the `data` that arrived on `channel`. On accepted, `*payload` is the message
  /// inside (valid until the next call) and the counter is remembered.
  Verdict open(std::string_view channel, std::span<const std::uint8_t> data, std::span<const std::uint8_t>* payload);
  /// The sender of the last lcmt_signed opened ("" if it was none), for a log line.
  const std::string& last_sender() const { return envelope_.sender; }

 private:
  TeamKey key_;
  std::int64_t floor_;
  std::map<std::string, std::int64_t, std::less<>> last_;  // channel '\n' sender -> counter last taken
  lcmt_signed envelope_;                                   // decoded into, storage reused
  std::string slot_;
};

}  // namespace cohort::runtime::lcm
