#pragma once
/// A pseudo-terminal pair made with openpty, raw (no echo, no line editing, no output
/// processing): an emulator keeps the master side and prints the slave side's path,
/// which a driver opens as it would a serial device.

#include <string>

namespace cohort::hw {

struct PtyPair {
  int master_fd = -1;
  int slave_fd = -1;          ///< Kept open by the emulator, so the device exists until it closes it.
  std::string slave_path;     ///< "/dev/pts/4".
};

/// Opens a raw pty pair. False with `error` set when openpty fails.
bool open_pty(PtyPair* out, std::string* error);

}  // namespace cohort::hw
