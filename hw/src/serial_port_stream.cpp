#include "cohort/hw/serial_port_stream.hpp"

#include <libserial/SerialPort.h>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace cohort::hw {

namespace {

bool baud_of(std::int32_t baud, LibSerial::BaudRate* out) {
  switch (baud) {
    case 4800: *out = LibSerial::BaudRate::BAUD_4800; return true;
    case 9600: *out = LibSerial::BaudRate::BAUD_9600; return true;
    case 19200: *out = LibSerial::BaudRate::BAUD_19200; return true;
    case 38400: *out = LibSerial::BaudRate::BAUD_38400; return true;
    case 57600: *out = LibSerial::BaudRate::BAUD_57600; return true;
    case 115200: *out = LibSerial::BaudRate::BAUD_115200; return true;
    default: return false;
  }
}

}  // namespace

bool is_supported_baud(std::int32_t baud) {
  LibSerial::BaudRate rate{};
  return baud_of(baud, &rate);
}

struct SerialPortStream::Port {
  std::unique_ptr<LibSerial::SerialPort> serial = std::make_unique<LibSerial::SerialPort>();
  bool open = false;

  // Closes the port: when it is done with, and when the line is gone (EIO once the
  // device is unplugged, or the pty's other side closed). libserial 1.0's Close
  // restores the settings it found first and throws when it cannot (as on a hung-up
  // line), leaving the port open for its destructor, which would throw again and end
  // the program. So then a live pty master takes the dead descriptor's place and Close
  // is tried again; should even that fail, the descriptor is closed here and the port
  // object let go of unclosed.
  void fail() {
    if (!open) return;
    open = false;
    try {
      serial->Close();
      return;
    } catch (const std::exception&) {
    }
    const int fd = serial->GetFileDescriptor();
    const int spare = posix_openpt(O_RDWR | O_NOCTTY);
    if (spare >= 0) {
      dup2(spare, fd);
      ::close(spare);
    }
    try {
      serial->Close();
    } catch (const std::exception&) {
      ::close(fd);
      static_cast<void>(serial.release());
    }
  }

  // After a read timed out: whether the line hung up meanwhile.
  bool hung_up() const {
    pollfd p{serial->GetFileDescriptor(), POLLIN, 0};
    return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
  }
};

SerialPortStream::SerialPortStream(std::unique_ptr<Port> port, std::string name)
    : port_(std::move(port)), name_(std::move(name)) {}

SerialPortStream::~SerialPortStream() { port_->fail(); }

std::unique_ptr<SerialPortStream> SerialPortStream::open(const std::string& device, std::int32_t baud,
                                                         std::string* error) {
  LibSerial::BaudRate rate{};
  if (!baud_of(baud, &rate)) {
    if (error) *error = device + ": baud rate " + std::to_string(baud) + " is not one a serial line takes";
    return nullptr;
  }
  // libserial words a missing device as its own close(-1)'s "Bad file descriptor".
  if (::access(device.c_str(), R_OK | W_OK) != 0) {
    if (error) *error = device + ": cannot open: " + std::strerror(errno);
    return nullptr;
  }
  auto port = std::make_unique<Port>();
  try {
    port->serial->Open(device);
    port->open = true;
    port->serial->SetBaudRate(rate);
    port->serial->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
    port->serial->SetParity(LibSerial::Parity::PARITY_NONE);
    port->serial->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
    port->serial->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
  } catch (const std::exception& e) {
    if (error) *error = device + ": cannot open: " + e.what();
    // Open may have failed after opening the descriptor (a file that is no terminal).
    port->open = port->serial->IsOpen();
    port->fail();
    return nullptr;
  }
  // Raising DTR tells a modem-controlled line the host is there; a pty has no modem
  // lines and refuses, which is no fault of the line.
  try {
    port->serial->SetDTR(true);
  } catch (const std::exception&) {
  }
  return std::unique_ptr<SerialPortStream>(new SerialPortStream(std::move(port), device));
}

bool SerialPortStream::is_open() const { return port_->open; }

bool SerialPortStream::write(std::span<const std::uint8_t> bytes) {
  if (!port_->open) return false;
  try {
    port_->serial->Write(LibSerial::DataBuffer(bytes.begin(), bytes.end()));
    port_->serial->DrainWriteBuffer();
    return true;
  } catch (const std::exception&) {
    port_->fail();
    return false;
  }
}

ReadResult SerialPortStream::read(std::span<std::uint8_t> out, int timeout_ms) {
  if (!port_->open) return {0, true};
  if (out.empty()) return {};
  try {
    // The first byte within the wait (libserial waits forever on 0 ms: ask for 1),
    // then whatever else has arrived, without waiting again.
    unsigned char first = 0;
    port_->serial->ReadByte(first, static_cast<std::size_t>(std::max(1, timeout_ms)));
    out[0] = first;
    std::size_t count = 1;
    const int available = port_->serial->GetNumberOfBytesAvailable();
    if (available > 0) {
      LibSerial::DataBuffer more;
      const auto wanted = std::min(out.size() - 1, static_cast<std::size_t>(available));
      try {
        port_->serial->Read(more, wanted, 1);
      } catch (const LibSerial::ReadTimeout&) {
        // Fewer than counted came in time: what did come is in `more`.
      }
      for (std::size_t i = 0; i < more.size() && count < out.size(); ++i) out[count++] = more[i];
    }
    return {count, false};
  } catch (const LibSerial::ReadTimeout&) {
    if (!port_->hung_up()) return {};
    port_->fail();
    return {0, true};
  } catch (const std::exception&) {
    port_->fail();
    return {0, true};
  }
}

void SerialPortStream::flush_input() {
  if (!port_->open) return;
  try {
    port_->serial->FlushInputBuffer();
  } catch (const std::exception&) {
    port_->fail();
  }
}

}  // namespace cohort::hw
