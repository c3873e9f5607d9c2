#include "cohort/hw/pty.hpp"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cohort::hw {

bool open_pty(PtyPair* out, std::string* error) {
  termios raw{};
  cfmakeraw(&raw);
  cfsetispeed(&raw, B38400);
  cfsetospeed(&raw, B38400);
  char name[128] = {};
  int master = -1, slave = -1;
  if (openpty(&master, &slave, name, &raw, nullptr) != 0) {
    if (error) *error = std::string("openpty: ") + std::strerror(errno);
    return false;
  }
  // Not handed down to programs the emulator (or a test) starts: a child holding the
  // master open would keep the device there after it is unplugged.
  fcntl(master, F_SETFD, FD_CLOEXEC);
  fcntl(slave, F_SETFD, FD_CLOEXEC);
  out->master_fd = master;
  out->slave_fd = slave;
  out->slave_path = name;
  return true;
}

}  // namespace cohort::hw
