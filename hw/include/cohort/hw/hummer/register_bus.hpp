#pragma once
/// The register bus the Hummer's PC104 boards sit on (report, section 5.2): a byte read
/// or written at an I/O port. On the vehicle it is port I/O (PortIoBus); in tests and
/// under `--emulate` it is the emulator (the same process's EmulatedBus, or
/// hummer-emulator's over a line: StreamBus). The Hummer classes never know which.

#include <cstdint>
#include <string>

namespace cohort::hw::hummer {

class RegisterBus {
 public:
  virtual ~RegisterBus() = default;
  /// Reads the byte at `port` into `value`; false when the bus cannot be read (the
  /// emulator's line is gone), `value` then untouched.
  virtual bool read(std::uint16_t port, std::uint8_t* value) = 0;
  /// Writes `value` at `port`; false when the bus cannot be written.
  virtual bool write(std::uint16_t port, std::uint8_t value) = 0;
  /// The bus's name for messages ("/dev/port", "emulator", "/dev/pts/4").
  virtual const std::string& name() const = 0;
};

/// What a busy-wait found.
enum class WaitResult : std::uint8_t {
  ready,      ///< The bits read as wanted.
  timed_out,  ///< They did not within the polls allowed.
  bus_failed, ///< A read failed.
};

/// Busy-waits on a status byte: reads `port` until `(byte & mask) == want`, at most
/// `max_polls` (> 0) reads. The last byte read goes to `last` when not null.
WaitResult wait_for_bits(RegisterBus& bus, std::uint16_t port, std::uint8_t mask, std::uint8_t want, int max_polls,
                         std::uint8_t* last = nullptr);

}  // namespace cohort::hw::hummer
