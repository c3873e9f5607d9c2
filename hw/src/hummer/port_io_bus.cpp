#include "cohort/hw/hummer/port_io_bus.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cohort::hw::hummer {

std::unique_ptr<PortIoBus> PortIoBus::open(const std::string& device, std::string* error) {
  const int fd = ::open(device.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    if (error) *error = "cannot open " + device + " for port I/O: " + std::strerror(errno);
    return nullptr;
  }
  return std::unique_ptr<PortIoBus>(new PortIoBus(fd, device));
}

PortIoBus::~PortIoBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool PortIoBus::read(std::uint16_t port, std::uint8_t* value) {
  std::uint8_t byte = 0;
  if (::pread(fd_, &byte, 1, static_cast<off_t>(port)) != 1) return false;
  *value = byte;
  return true;
}

bool PortIoBus::write(std::uint16_t port, std::uint8_t value) {
  return ::pwrite(fd_, &value, 1, static_cast<off_t>(port)) == 1;
}

}  // namespace cohort::hw::hummer
