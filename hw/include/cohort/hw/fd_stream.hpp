#pragma once
/// A ByteStream on a file descriptor: a pty (either side), a pipe pair, a socket. Reads
/// wait with poll(); the emulators serve their ptys' master side with it, and tests hand
/// drivers a socket pair or a pty's slave side.

#include "cohort/hw/byte_stream.hpp"

#include <string>

namespace cohort::hw {

class FdStream final : public ByteStream {
 public:
  /// Takes `fd` (>= 0, owned: closed by close() and the destructor) and names it `name`.
  /// Makes it non-blocking.
  FdStream(int fd, std::string name);
  ~FdStream() override;
  FdStream(const FdStream&) = delete;
  FdStream& operator=(const FdStream&) = delete;

  bool write(std::span<const std::uint8_t> bytes) override;
  ReadResult read(std::span<std::uint8_t> out, int timeout_ms) override;
  void flush_input() override;
  bool is_open() const override { return fd_ >= 0; }
  const std::string& name() const override { return name_; }

  /// The descriptor (-1 once closed), for a caller's own poll().
  int fd() const { return fd_; }
  /// Closes the descriptor now (a pty's master side closed is its device unplugged).
  void close();

 private:
  int fd_ = -1;
  std::string name_;
};

}  // namespace cohort::hw
