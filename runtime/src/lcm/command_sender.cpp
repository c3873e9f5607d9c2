#include "cohort/runtime/lcm/command_sender.hpp"

namespace cohort::runtime::lcm {

CommandSender::CommandSender(::lcm::LCM& bus, const TeamKey* key, std::string_view role) : bus_(bus) {
  if (key) signer_.emplace(*key, unique_sender_name(role));
}

bool CommandSender::publish_signed(const std::string& channel) {
  if (!signer_->sign(channel, encoded_, signed_)) return false;
  return bus_.publish(channel, signed_.data(), static_cast<unsigned>(signed_.size())) == 0;
}

}  // namespace cohort::runtime::lcm
