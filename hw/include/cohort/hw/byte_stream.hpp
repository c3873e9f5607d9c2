#pragma once
/// The byte stream a hardware driver talks to its device through: a serial port
/// (SerialPortStream, on libserial), any file descriptor (FdStream: a pty, a pipe, a
/// socket pair) or a test's own. The same driver runs against the real device and
/// against an emulator this way (docs/hardware.md).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace cohort::hw {

/// What a read found: bytes (count > 0), nothing within the wait (count 0), or a line
/// that is gone (closed: the device unplugged, the pty's other side closed).
struct ReadResult {
  std::size_t count = 0;
  bool closed = false;
};

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  /// Writes every byte of `bytes`; false when the line is gone (nothing more can be
  /// written; the stream stays closed).
  virtual bool write(std::span<const std::uint8_t> bytes) = 0;
  /// Reads what has arrived into `out` (at most out.size() bytes), waiting up to
  /// `timeout_ms` (>= 0) for the first byte. Never blocks longer than that.
  virtual ReadResult read(std::span<std::uint8_t> out, int timeout_ms) = 0;
  /// Discards what has arrived and was not read (stale input).
  virtual void flush_input() = 0;
  /// False once the line is gone.
  virtual bool is_open() const = 0;
  /// The device's name for messages ("/dev/ttyS0", "/dev/pts/4", "socketpair").
  virtual const std::string& name() const = 0;
};

}  // namespace cohort::hw
