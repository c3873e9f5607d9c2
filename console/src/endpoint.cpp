#include "cohort/console/endpoint.hpp"

#include <arpa/inet.h>

#include <array>
#include <charconv>

namespace cohort::console {
namespace {

bool is_ipv4(const std::string& a) {
  std::array<unsigned char, 4> bytes{};
  return inet_pton(AF_INET, a.c_str(), bytes.data()) == 1;
}

bool is_ipv6(const std::string& a) {
  std::array<unsigned char, 16> bytes{};
  return inet_pton(AF_INET6, a.c_str(), bytes.data()) == 1;
}

}  // namespace

bool parse_endpoint(std::string_view text, Endpoint* out, std::string* error) {
  auto fail = [&](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  Endpoint e;
  std::string_view port_text = text;
  if (!text.empty() && text.front() == '[') {
    const auto close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':')
      return fail("'" + std::string(text) + "': an IPv6 address is written [ADDR]:PORT");
    e.address = std::string(text.substr(1, close - 1));
    port_text = text.substr(close + 2);
    if (!is_ipv6(e.address)) return fail("'" + e.address + "' is not an IPv6 address");
  } else if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    e.address = std::string(text.substr(0, colon));
    port_text = text.substr(colon + 1);
    if (e.address == "localhost") e.address = "127.0.0.1";
    if (e.address.find(':') != std::string::npos)
      return fail("'" + std::string(text) + "': an IPv6 address is written [ADDR]:PORT");
    if (!is_ipv4(e.address)) return fail("'" + e.address + "' is not a numeric IPv4 address (or localhost)");
  }
  unsigned value = 0;
  const auto* end = port_text.data() + port_text.size();
  const auto [ptr, ec] = std::from_chars(port_text.data(), end, value);
  if (port_text.empty() || ec != std::errc() || ptr != end || value > 65535)
    return fail("'" + std::string(port_text) + "' is not a port (a whole number 0..65535)");
  e.port = static_cast<std::uint16_t>(value);
  *out = std::move(e);
  return true;
}

bool is_loopback(const Endpoint& endpoint) {
  std::array<unsigned char, 16> bytes{};
  if (inet_pton(AF_INET, endpoint.address.c_str(), bytes.data()) == 1) return bytes[0] == 127;
  if (inet_pton(AF_INET6, endpoint.address.c_str(), bytes.data()) == 1) {
    for (std::size_t i = 0; i < 15; ++i)
      if (bytes[i] != 0) return false;
    return bytes[15] == 1;
  }
  return false;
}

std::string to_string(const Endpoint& endpoint) {
  const bool v6 = endpoint.address.find(':') != std::string::npos;
  return (v6 ? "[" + endpoint.address + "]" : endpoint.address) + ":" + std::to_string(endpoint.port);
}

}  // namespace cohort::console
