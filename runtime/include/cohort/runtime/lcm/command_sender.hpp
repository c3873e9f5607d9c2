#pragma once
/// Where a sender of command-like messages publishes them (docs/security.md): as they
/// are without a team key (byte for byte what Cohort always sent), signed with one.

#include "cohort/runtime/lcm/signer.hpp"
#include "cohort/runtime/lcm/team_key.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::runtime::lcm {

class CommandSender {
 public:
  /// Publishes on `bus` (which must outlive the sender), signed with `key` (null: as
  /// they are) under a sender name unique to this object (unique_sender_name(role)).
  CommandSender(::lcm::LCM& bus, const TeamKey* key, std::string_view role);

  /// Publishes `message` on `channel`. False when it cannot be encoded or published.
  template <class Message>
  bool publish(const std::string& channel, const Message& message) {
    if (!signer_) return bus_.publish(channel, &message) == 0;
    const int size = message.getEncodedSize();
    if (size < 0) return false;
    encoded_.resize(static_cast<std::size_t>(size));
    if (message.encode(encoded_.data(), 0, size) != size) return false;
    return publish_signed(channel);
  }

  bool keyed() const { return signer_.has_value(); }
  ::lcm::LCM& bus() { return bus_; }

 private:
  bool publish_signed(const std::string& channel);
  ::lcm::LCM& bus_;
  std::optional<Signer> signer_;
  std::vector<std::uint8_t> encoded_, signed_;
};

}  // namespace cohort::runtime::lcm
