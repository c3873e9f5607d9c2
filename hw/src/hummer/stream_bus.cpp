#include "cohort/hw/hummer/stream_bus.hpp"

#include "cohort/hw/fd_stream.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace cohort::hw::hummer {

StreamBus::StreamBus(std::unique_ptr<ByteStream> stream, int reply_timeout_ms)
    : stream_(std::move(stream)), reply_timeout_ms_(reply_timeout_ms) {}

std::unique_ptr<StreamBus> StreamBus::open(const std::string& device, int reply_timeout_ms, std::string* error) {
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (error) *error = "cannot open " + device + ": " + std::strerror(errno);
    return nullptr;
  }
  // Raw, 8N1 at 38400: every byte as it is, none waited for by the line discipline.
  termios t{};
  if (::tcgetattr(fd, &t) == 0) {
    ::cfmakeraw(&t);
    ::cfsetspeed(&t, B38400);
    t.c_cflag |= CLOCAL | CREAD;
    ::tcsetattr(fd, TCSANOW, &t);
  }
  return std::make_unique<StreamBus>(std::make_unique<FdStream>(fd, device), reply_timeout_ms);
}

bool StreamBus::write(std::uint16_t port, std::uint8_t value) {
  const std::array<std::uint8_t, 4> request{kBusWrite, static_cast<std::uint8_t>(port >> 8),
                                            static_cast<std::uint8_t>(port & 0xFF), value};
  return stream_->write(request);
}

bool StreamBus::read(std::uint16_t port, std::uint8_t* value) {
  stream_->flush_input();
  const std::array<std::uint8_t, 3> request{kBusRead, static_cast<std::uint8_t>(port >> 8),
                                            static_cast<std::uint8_t>(port & 0xFF)};
  if (!stream_->write(request)) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(reply_timeout_ms_);
  std::array<std::uint8_t, 2> reply{};
  std::size_t have = 0;
  while (have < reply.size()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) break;
    const ReadResult r = stream_->read(std::span(reply).subspan(have), static_cast<int>(left.count()));
    if (r.closed) return false;
    if (r.count == 0) break;
    have += r.count;
    if (have >= 1 && reply[0] != kBusReply) {  // out of step: drop the byte
      reply[0] = reply[1];
      --have;
    }
  }
  if (have < reply.size()) {
    ++timeouts_;
    return false;
  }
  *value = reply[1];
  return true;
}

}  // namespace cohort::hw::hummer
