#pragma once
/// The emulator's side of a StreamBus (hummer/stream_bus.hpp): takes the request bytes
/// that arrive on a line and carries them out on a RegisterBus, answering reads.
/// A partial request waits for the rest; a byte that starts no request is dropped and
/// counted.

#include "cohort/hw/hummer/register_bus.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cohort::hw::emulator {

class BusServer {
 public:
  /// Serves `bus` (must outlive the server).
  explicit BusServer(hummer::RegisterBus& bus) : bus_(bus) {}
  /// Carries out what `bytes` complete, appending the answers to `replies`.
  void take(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>* replies);
  std::uint64_t requests() const { return requests_; }
  std::uint64_t dropped_bytes() const { return dropped_; }

 private:
  hummer::RegisterBus& bus_;
  std::array<std::uint8_t, 4> request_{};
  std::size_t have_ = 0;
  std::uint64_t requests_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace cohort::hw::emulator
