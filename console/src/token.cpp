#include "cohort/console/token.hpp"

#include <cstdint>
#include <random>

namespace cohort::console {

std::string generate_token() {
  // std::random_device reads the kernel's random source on Linux (getrandom).
  std::random_device source;
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t word = source();
    for (int shift = 28; shift >= 0; shift -= 4) token.push_back(kHex[(word >> shift) & 0xFU]);
  }
  return token;
}

bool is_valid_token(std::string_view token, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (token.size() < 8 || token.size() > 256) return fail("a token has 8 to 256 characters");
  for (const char c : token) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '.' || c == '_' || c == '~';
    if (!ok) return fail(std::string("a token is made of letters, digits and -._~, not '") + c + "'");
  }
  return true;
}

bool token_matches(std::string_view given, std::string_view expected) {
  if (given.size() != expected.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < given.size(); ++i)
    difference |= static_cast<unsigned char>(given[i] ^ expected[i]);
  return difference == 0;
}

}  // namespace cohort::console
