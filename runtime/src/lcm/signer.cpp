#include "cohort/runtime/lcm/signer.hpp"

#include "command_mac.hpp"

#include "cohort/lcmt_signed.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>

namespace cohort::runtime::lcm {

std::string unique_sender_name(std::string_view role) {
  static std::atomic<unsigned> calls{0};
  char host[64] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const std::string tail = ":" + std::to_string(getpid()) + ":" + std::to_string(++calls);
  std::string name(role.substr(0, 16));
  name += ":";
  name += std::string_view(host).substr(0, 63 - name.size() - tail.size());
  return name + tail;
}

// HMAC-SHA512-256 is plain C in libsodium: it needs no sodium_init.
Signer::Signer(const TeamKey& key, std::string sender) : key_(key), sender_(std::move(sender)) {}

bool Signer::sign(std::string_view channel, std::span<const std::uint8_t> message, std::vector<std::uint8_t>& out) {
  if (message.size() > static_cast<std::size_t>(INT_MAX / 2)) return false;
  const auto now_us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  counter_ = std::max<std::int64_t>(counter_ + 1, now_us);
  lcmt_signed envelope;
  envelope.sender = sender_;
  envelope.counter = counter_;
  const CommandMac mac = command_mac(key_, channel, sender_, counter_, message);
  std::copy(mac.begin(), mac.end(), envelope.mac);
  envelope.payload_size = static_cast<std::int32_t>(message.size());
  envelope.payload.assign(message.begin(), message.end());
  const int size = envelope.getEncodedSize();
  out.resize(static_cast<std::size_t>(size));
  return envelope.encode(out.data(), 0, size) == size;
}

}  // namespace cohort::runtime::lcm
