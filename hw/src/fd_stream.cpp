#include "cohort/hw/fd_stream.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

namespace cohort::hw {

FdStream::FdStream(int fd, std::string name) : fd_(fd), name_(std::move(name)) {
  if (fd_ >= 0) {
    const int flags = fcntl(fd_, F_GETFL);
    if (flags >= 0) fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  }
}

FdStream::~FdStream() { close(); }

void FdStream::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool FdStream::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (fd_ >= 0 && done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // The other side is slow to read: wait for room, but not forever.
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) > 0 && (p.revents & POLLOUT) != 0) continue;
    }
    close();
    return false;
  }
  return fd_ >= 0;
}

ReadResult FdStream::read(std::span<std::uint8_t> out, int timeout_ms) {
  ReadResult r;
  if (fd_ < 0) return {0, true};
  if (out.empty()) return r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) return {static_cast<std::size_t>(n), false};
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      // End of file, or EIO on a pty whose other side is gone.
      close();
      return {0, true};
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return r;
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready == 0) return r;
    if (ready < 0 && errno != EINTR) {
      close();
      return {0, true};
    }
  }
}

void FdStream::flush_input() {
  if (fd_ < 0) return;
  if (isatty(fd_)) tcflush(fd_, TCIFLUSH);
  // Whatever tcflush leaves (a pipe or a socket has no queue to flush): read it away.
  std::uint8_t sink[256];
  while (::read(fd_, sink, sizeof sink) > 0) {
  }
}

}  // namespace cohort::hw
