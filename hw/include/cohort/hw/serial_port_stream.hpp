#pragma once
/// A ByteStream on a serial device through libserial's LibSerial::SerialPort: the line a
/// driver opens on a robot (a real port, or an emulator's pty in tests). Opened raw,
/// 8 data bits, no parity, 1 stop bit, no flow control, at the baud rate asked for.
/// libserial is linked by cohort::hw alone; its header stays out of this one.

#include "cohort/hw/byte_stream.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace cohort::hw {

/// The baud rates a serial line may be opened at.
bool is_supported_baud(std::int32_t baud);

class SerialPortStream final : public ByteStream {
 public:
  /// Opens `device` raw 8N1 at `baud` (a supported rate). Null with `error` set
  /// ("/dev/ttyS0: cannot open: ...") when it cannot be opened or configured.
  static std::unique_ptr<SerialPortStream> open(const std::string& device, std::int32_t baud, std::string* error);
  ~SerialPortStream() override;
  SerialPortStream(const SerialPortStream&) = delete;
  SerialPortStream& operator=(const SerialPortStream&) = delete;

  bool write(std::span<const std::uint8_t> bytes) override;
  ReadResult read(std::span<std::uint8_t> out, int timeout_ms) override;
  void flush_input() override;
  bool is_open() const override;
  const std::string& name() const override { return name_; }

 private:
  struct Port;
  SerialPortStream(std::unique_ptr<Port> port, std::string name);
  std::unique_ptr<Port> port_;
  std::string name_;
};

}  // namespace cohort::hw
