#pragma once
/// Where a console listens: an IP address and a TCP port, as `--serve [ADDR:]PORT`,
/// `--public-view [ADDR:]PORT` and `mlab watch [ADDR:]PORT` write them. The address
/// defaults to the loopback one, so a console is reachable from this machine only
/// unless it is told otherwise.

#include <cstdint>
#include <string>
#include <string_view>

namespace cohort::console {

struct Endpoint {
  std::string address = "127.0.0.1";  ///< A numeric IPv4 or IPv6 address (no brackets).
  std::uint16_t port = 0;             ///< 0: any free port (the server reports which).
};

/// Parses "PORT", "ADDR:PORT" or "[IPV6]:PORT"; "localhost" stands for 127.0.0.1.
/// False, with a message naming the part that is wrong, for an address that is not a
/// numeric IPv4 or IPv6 address or a port that is not a whole number 0..65535.
bool parse_endpoint(std::string_view text, Endpoint* out, std::string* error);

/// True for 127.0.0.0/8 and ::1: only this machine can connect.
bool is_loopback(const Endpoint& endpoint);

/// "127.0.0.1:8080", "[::1]:8080".
std::string to_string(const Endpoint& endpoint);

}  // namespace cohort::console
