// The byte streams drivers talk through, over a real pty: a serial port opened with
// libserial on the slave side and a file descriptor on the master side.
#include "cohort/hw/fd_stream.hpp"
#include "cohort/hw/pty.hpp"
#include "cohort/hw/serial_port_stream.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <vector>

using namespace cohort::hw;

namespace {

// Reads until `n` bytes came or a read found nothing within a generous wait.
std::vector<std::uint8_t> read_n(ByteStream& s, std::size_t n) {
  std::vector<std::uint8_t> got;
  std::array<std::uint8_t, 64> buffer{};
  while (got.size() < n) {
    const ReadResult r = s.read(buffer, 2000);
    if (r.count == 0) break;
    got.insert(got.end(), buffer.begin(), buffer.begin() + static_cast<long>(r.count));
  }
  return got;
}

}  // namespace

TEST_CASE("a serial port opened on a pty carries bytes both ways") {
  PtyPair pty;
  std::string error;
  REQUIRE(open_pty(&pty, &error));
  FdStream master(pty.master_fd, "master");
  auto port = SerialPortStream::open(pty.slave_path, 38400, &error);
  REQUIRE(port);
  CHECK(port->name() == pty.slave_path);
  const std::vector<std::uint8_t> out{0x01, 0x02, 0x00, 0x07, 0x0A, 0x5C, 0x00, 0xFF, 0x0D, 0x0A};
  REQUIRE(port->write(out));
  CHECK(read_n(master, out.size()) == out);  // raw: no byte translated
  REQUIRE(master.write(out));
  CHECK(read_n(*port, out.size()) == out);
  ::close(pty.slave_fd);
}

TEST_CASE("stale input is flushed and a read with nothing to read waits and returns none") {
  PtyPair pty;
  std::string error;
  REQUIRE(open_pty(&pty, &error));
  FdStream master(pty.master_fd, "master");
  auto port = SerialPortStream::open(pty.slave_path, 9600, &error);
  REQUIRE(port);
  const std::vector<std::uint8_t> stale{1, 2, 3, 4};
  REQUIRE(master.write(stale));
  // Wait until the bytes have arrived, then flush them.
  std::array<std::uint8_t, 1> one{};
  REQUIRE(port->read(one, 2000).count == 1);
  port->flush_input();
  const ReadResult r = port->read(one, 20);
  CHECK(r.count == 0);
  CHECK_FALSE(r.closed);
  ::close(pty.slave_fd);
}

TEST_CASE("a port whose pty is closed on the other side reports the line gone, and closes cleanly") {
  PtyPair pty;
  std::string error;
  REQUIRE(open_pty(&pty, &error));
  auto port = SerialPortStream::open(pty.slave_path, 38400, &error);
  REQUIRE(port);
  ::close(pty.master_fd);
  ::close(pty.slave_fd);
  std::array<std::uint8_t, 8> buffer{};
  ReadResult r;
  for (int i = 0; i < 20 && !r.closed; ++i) r = port->read(buffer, 50);
  CHECK(r.closed);
  CHECK_FALSE(port->is_open());
  const std::vector<std::uint8_t> out{1};
  CHECK_FALSE(port->write(out));
  port.reset();  // no throw out of libserial's destructor
}

TEST_CASE("a device that does not exist or a baud rate no line takes is refused with the reason") {
  std::string error;
  CHECK_FALSE(SerialPortStream::open("/dev/no-such-port", 38400, &error));
  CHECK(error.find("/dev/no-such-port: cannot open") == 0);
  CHECK_FALSE(SerialPortStream::open("/dev/null", 12345, &error));
  CHECK(error == "/dev/null: baud rate 12345 is not one a serial line takes");
  CHECK(is_supported_baud(38400));
  CHECK_FALSE(is_supported_baud(38401));
}

TEST_CASE("a file descriptor stream reports end of line when the other side closes") {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  FdStream in(fds[0], "pipe");
  ::close(fds[1]);
  std::array<std::uint8_t, 4> buffer{};
  const ReadResult r = in.read(buffer, 1000);
  CHECK(r.closed);
  CHECK_FALSE(in.is_open());
}
