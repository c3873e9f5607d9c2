#include "cohort/hw/emulator/bus_server.hpp"

#include "cohort/hw/hummer/stream_bus.hpp"

namespace cohort::hw::emulator {

void BusServer::take(std::span<const std::uint8_t> bytes, std::vector<std::uint8_t>* replies) {
  for (const std::uint8_t byte : bytes) {
    if (have_ == 0 && byte != hummer::kBusWrite && byte != hummer::kBusRead) {
      ++dropped_;
      continue;
    }
    request_[have_++] = byte;
    const auto port = static_cast<std::uint16_t>((request_[1] << 8) | request_[2]);
    if (request_[0] == hummer::kBusRead && have_ == 3) {
      std::uint8_t value = 0xFF;
      bus_.read(port, &value);
      replies->push_back(hummer::kBusReply);
      replies->push_back(value);
      have_ = 0;
      ++requests_;
    } else if (request_[0] == hummer::kBusWrite && have_ == 4) {
      bus_.write(port, request_[3]);
      have_ = 0;
      ++requests_;
    }
  }
}

}  // namespace cohort::hw::emulator
