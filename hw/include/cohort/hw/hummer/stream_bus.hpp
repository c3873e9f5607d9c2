#pragma once
/// The register bus over a byte line, to a stack in another process (hummer-emulator):
/// a write is `'w' PORT_HI PORT_LO VALUE`, a read `'r' PORT_HI PORT_LO`, answered with
/// `'R' VALUE` (Cohort's own framing). Writes are not answered, so they stream; each
/// read flushes what came late, then waits for its answer up to `reply_timeout_ms` (1 s, as a Nomad's host waits:
/// one machine running the emulator and the robots may stall for a while). A
/// read unanswered in time, or a line that is gone, fails (the classes report it).

#include "cohort/hw/byte_stream.hpp"
#include "cohort/hw/hummer/register_bus.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace cohort::hw::hummer {

inline constexpr std::uint8_t kBusWrite = 'w';
inline constexpr std::uint8_t kBusRead = 'r';
inline constexpr std::uint8_t kBusReply = 'R';

class StreamBus final : public RegisterBus {
 public:
  /// Takes `stream` (not null).
  explicit StreamBus(std::unique_ptr<ByteStream> stream, int reply_timeout_ms = 1000);
  /// Opens `device` (a pty, or a serial line at 38400 baud) raw, as a file descriptor.
  /// Null with `error` naming the device and why when it cannot.
  static std::unique_ptr<StreamBus> open(const std::string& device, int reply_timeout_ms, std::string* error);
  bool read(std::uint16_t port, std::uint8_t* value) override;
  bool write(std::uint16_t port, std::uint8_t value) override;
  const std::string& name() const override { return stream_->name(); }
  /// Reads that found no answer in time.
  std::uint64_t timeouts() const { return timeouts_; }

 private:
  std::unique_ptr<ByteStream> stream_;
  int reply_timeout_ms_;
  std::uint64_t timeouts_ = 0;
};

}  // namespace cohort::hw::hummer
