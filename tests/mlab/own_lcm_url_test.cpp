// The LCM URL a run picks for itself: its port and its robots' link ports, all free.

#include "cohort/mlab/run/own_lcm_url.hpp"

#include <catch2/catch.hpp>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace {

long port_of(const std::string& url) {
  const auto colon = url.rfind(':');
  return std::stol(url.substr(colon + 1, url.find('?') - colon - 1));
}

// Holds UDP `port` as any socket would (no SO_REUSEADDR) while it lives.
struct HeldPort {
  int fd = -1;
  explicit HeldPort(long port) {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ~HeldPort() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

TEST_CASE("a run's own LCM URL leaves out a port whose link range another socket holds") {
  const long pid = static_cast<long>(getpid());
  const std::string first = cohort::mlab::own_lcm_url(pid, 4);
  CHECK(first.rfind("udpm://239.255.76.67:", 0) == 0);
  CHECK(first.find("?ttl=0") != std::string::npos);
  const long port = port_of(first);
  CHECK(port >= 40000);
  CHECK(port + 4 < 60000);
  // Robot 2's link port taken: no run port whose robots 0..3 would reach it.
  const HeldPort held(port + 3);
  REQUIRE(held.fd >= 0);
  const long next = port_of(cohort::mlab::own_lcm_url(pid, 4));
  CHECK((next > port + 3 || next + 4 < port + 3));
}
