#include "command_mac.hpp"

#include <sodium.h>

namespace cohort::runtime::lcm {
namespace {

void add_number(crypto_auth_hmacsha512256_state& state, std::uint64_t n) {
  std::uint8_t bytes[8];
  for (int k = 0; k < 8; ++k) bytes[k] = static_cast<std::uint8_t>(n >> (56 - 8 * k));
  crypto_auth_hmacsha512256_update(&state, bytes, sizeof bytes);
}

void add_bytes(crypto_auth_hmacsha512256_state& state, const void* data, std::size_t size) {
  add_number(state, size);
  crypto_auth_hmacsha512256_update(&state, static_cast<const unsigned char*>(data), size);
}

}  // namespace

CommandMac command_mac(const TeamKey& key, std::string_view channel, std::string_view sender, std::int64_t counter,
                       std::span<const std::uint8_t> payload) {
  static_assert(std::tuple_size_v<CommandMac> == crypto_auth_BYTES);
  crypto_auth_hmacsha512256_state state;
  crypto_auth_hmacsha512256_init(&state, key.bytes.data(), key.bytes.size());
  add_bytes(state, channel.data(), channel.size());
  add_bytes(state, sender.data(), sender.size());
  add_number(state, static_cast<std::uint64_t>(counter));
  add_bytes(state, payload.data(), payload.size());
  CommandMac mac;
  crypto_auth_hmacsha512256_final(&state, mac.data());
  sodium_memzero(&state, sizeof state);
  return mac;
}

}  // namespace cohort::runtime::lcm
