// The Hummer's register bus: port I/O that fails cleanly where it cannot open, the
// emulator's bus dispatching ports to its boards, and the busy-wait on a status bit.
#include "cohort/hw/emulator/emulated_bus.hpp"
#include "cohort/hw/hummer/port_io_bus.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace cohort::hw;

namespace {

// A board whose status port reads busy a set number of times, then ready; its data
// port keeps what was written.
class BusyBoard final : public emulator::RegisterDevice {
 public:
  explicit BusyBoard(int busy_reads) : busy_reads_(busy_reads) {}
  std::uint8_t read_register(std::uint16_t offset) override {
    if (offset == 1) return data_;
    ++status_reads;
    return busy_reads_-- > 0 ? 0x01 : 0x04;
  }
  void write_register(std::uint16_t offset, std::uint8_t value) override {
    writes.push_back({offset, value});
    if (offset == 1) data_ = value;
  }
  int status_reads = 0;
  std::vector<std::pair<std::uint16_t, std::uint8_t>> writes;

 private:
  int busy_reads_;
  std::uint8_t data_ = 0;
};

}  // namespace

TEST_CASE("port I/O on a device that cannot be opened fails with the device and the reason") {
  std::string error;
  CHECK_FALSE(hummer::PortIoBus::open("/nonexistent/port", &error));
  CHECK(error == "cannot open /nonexistent/port for port I/O: No such file or directory");
}

TEST_CASE("the emulator's bus reaches each board at its ports and reads 0xFF where none is") {
  emulator::EmulatedBus bus;
  BusyBoard a(0), b(0);
  REQUIRE(bus.map(0x300, 2, &a));
  REQUIRE(bus.map(0x304, 2, &b));
  CHECK_FALSE(bus.map(0x301, 4, &b));  // overlaps both
  REQUIRE(bus.write(0x301, 0x5A));
  REQUIRE(bus.write(0x305, 0xA5));
  std::uint8_t v = 0;
  REQUIRE(bus.read(0x301, &v));
  CHECK(v == 0x5A);
  REQUIRE(bus.read(0x305, &v));
  CHECK(v == 0xA5);
  REQUIRE(bus.read(0x302, &v));
  CHECK(v == 0xFF);
  CHECK(bus.write(0x3FF, 1));
  CHECK(bus.stats().unmapped == 2);
  CHECK(a.writes == std::vector<std::pair<std::uint16_t, std::uint8_t>>{{1, 0x5A}});
}

TEST_CASE("the busy-wait polls the status until the bit clears, and gives up after its polls") {
  emulator::EmulatedBus bus;
  BusyBoard board(3);
  REQUIRE(bus.map(0x300, 2, &board));
  std::uint8_t last = 0;
  CHECK(hummer::wait_for_bits(bus, 0x300, 0x01, 0x00, 10, &last) == hummer::WaitResult::ready);
  CHECK(board.status_reads == 4);
  CHECK(last == 0x04);
  BusyBoard stuck(1000);
  REQUIRE(bus.map(0x308, 2, &stuck));
  CHECK(hummer::wait_for_bits(bus, 0x308, 0x01, 0x00, 50) == hummer::WaitResult::timed_out);
  CHECK(stuck.status_reads == 50);
}
