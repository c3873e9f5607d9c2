#pragma once
/// One emulated device's serial line: a pty whose master side the emulator holds,
/// with the faults a test turns on. Bytes each way may be dropped or corrupted (a bit
/// flipped) at a rate, replies held back for a delay; a frozen line takes nothing and
/// answers nothing; an unplugged one has its pty closed (the device is gone, as when a
/// USB adapter is pulled) until it is plugged in again, on a new pty. With a link path
/// the line keeps a symbolic link there to its current pty, as udev keeps
/// /dev/serial/by-id, so a driver finds the device again where it was.

#include "cohort/hw/fd_stream.hpp"
#include "cohort/runtime/rng.hpp"

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cohort::hw::emulator {

/// The faults of a line.
struct LineFaults {
  double drop_rate = 0.0;      ///< Each byte, either way, lost with this probability (0..1).
  double corrupt_rate = 0.0;   ///< Each byte, either way, one bit flipped with this probability (0..1).
  double delay_s = 0.0;        ///< What the device sends leaves this much later (>= 0).
  bool frozen = false;         ///< The device takes nothing (its input is lost) and sends nothing.
};

struct LineStats {
  std::uint64_t bytes_in = 0;         ///< Bytes from the host that reached the device.
  std::uint64_t bytes_out = 0;        ///< Bytes the device sent that left on the line.
  std::uint64_t dropped_bytes = 0;
  std::uint64_t corrupted_bytes = 0;
  std::uint64_t frozen_bytes = 0;     ///< Host bytes lost to a frozen device.
  std::uint64_t delayed_sends = 0;    ///< Sends held back by a delay.
  std::uint64_t overflow_bytes = 0;   ///< Sent while the pty's buffer was full (nobody reading): lost.
  std::uint64_t unplugs = 0;
};

class EmulatedLine {
 public:
  /// A line whose faults draw from `seed`; `link_path` "" for none.
  EmulatedLine(std::string link_path, std::uint64_t seed);
  ~EmulatedLine();
  EmulatedLine(const EmulatedLine&) = delete;
  EmulatedLine& operator=(const EmulatedLine&) = delete;

  /// Opens a new pty (and points the link at it). False with `error` when it cannot.
  bool plug(std::string* error);
  /// Closes the pty and removes the link: the device is gone.
  void unplug();
  bool plugged() const { return master_ != nullptr; }
  /// The path a driver opens: the link when there is one, else the pty's slave.
  std::string path() const;
  /// The pty's slave path ("" unplugged).
  const std::string& pty_path() const { return pty_path_; }
  /// The master's descriptor for poll(), -1 unplugged.
  int fd() const;

  /// Takes what the host sent (within `timeout_ms`, which may be 0), through the faults.
  std::vector<std::uint8_t> receive(int timeout_ms);
  /// Sends `bytes` at `now_s` through the faults (now, or after the delay).
  void send(std::span<const std::uint8_t> bytes, double now_s);
  /// Puts on the line what the delay held back until `now_s`.
  void flush(double now_s);
  /// When the next held-back send is due (+infinity when none).
  double next_due_s() const;

  LineFaults faults;
  const LineStats& stats() const { return stats_; }

 private:
  // Drops or corrupts `bytes` as the faults say, in place.
  void spoil(std::vector<std::uint8_t>& bytes);
  void write_now(std::span<const std::uint8_t> bytes);
  std::string link_path_;
  std::string pty_path_;
  std::unique_ptr<FdStream> master_;
  int slave_fd_ = -1;
  runtime::Rng rng_;
  struct Held {
    double due_s = 0.0;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Held> held_;
  LineStats stats_;
};

}  // namespace cohort::hw::emulator
