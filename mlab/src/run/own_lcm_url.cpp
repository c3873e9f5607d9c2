#include "cohort/mlab/run/own_lcm_url.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>

namespace cohort::mlab {
namespace {

constexpr long kFirstPort = 40000;
constexpr long kPorts = 20000;

// True when no socket here holds UDP `port`: a bind without SO_REUSEADDR succeeds
// only then (LCM's sockets, which share theirs, hold it as well).
bool port_is_free(long port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return free;
}

// The run's port and its robots' link ports, port .. port + robots, are all free.
bool range_is_free(long port, int robots) {
  for (long p = port; p <= port + robots; ++p)
    if (!port_is_free(p)) return false;
  return true;
}

}  // namespace

std::string own_lcm_url(long pid, int robots) {
  robots = std::clamp(robots, 0, static_cast<int>(kPorts) - 1);
  const long starts = kPorts - robots;  // a run port whose links stay below kFirstPort + kPorts
  long port = kFirstPort + (pid < 0 ? -pid : pid) % starts;
  for (long tried = 0; tried < starts && !range_is_free(port, robots); ++tried)
    port = kFirstPort + (port - kFirstPort + 1) % starts;
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

}  // namespace cohort::mlab
