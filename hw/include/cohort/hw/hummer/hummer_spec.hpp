#pragma once
/// What follows `--hw hummer` on a robot executable's command line (docs/hardware.md):
/// nothing, or `:` then KEY=VALUE settings, comma-separated:
///   serial=DEVICE    the stack's register bus over a line (hummer-emulator's pty, or
///                    a serial link to a stack), instead of port I/O
///   timeout=S        how long a read over that line may wait for its answer (1 s)
///   port=DEVICE      port I/O through this device (/dev/port)
///   x=M,y=M          where the vehicle stands when the robot starts (world frame), and
///   heading=DEG      which way it faces; without heading, the compass says
///   max_speed=M/S    the fastest set speed (20 mph: 8.94)

#include "cohort/hw/hummer/hummer_body.hpp"

#include <string>
#include <string_view>

namespace cohort::hw::hummer {

struct HummerSpec {
  std::string serial;               ///< "" for port I/O.
  std::string port = "/dev/port";
  double reply_timeout_s = 1.0;     ///< serial=: a read's answer waited for this long.
  HummerBodyConfig body;
};

/// Reads a spec. False with `error` ("x=abc: needs a number", "y= without x=", an
/// unknown key...) for anything else.
bool parse_hummer_spec(std::string_view spec, HummerSpec* out, std::string* error);

}  // namespace cohort::hw::hummer
