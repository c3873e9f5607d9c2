#pragma once
/// The Nomad 150 / 200 / Scout serial protocol between the host and the base's
/// controller (../shared/reference/hardware-protocols.md; docs/hardware.md): the
/// command codes and what each packet carries. A packet is 0x01, its length (16 bits,
/// little-endian: type + payload + checksum), the type, the payload, the checksum (the
/// sum of every byte before it, mod 256) and 0x5C. Every motion or configuration
/// command is answered with a packet of its own type carrying the State; NAK refuses.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace cohort::hw::nomad {

inline constexpr std::uint8_t kStartByte = 0x01;
inline constexpr std::uint8_t kEndByte = 0x5C;
/// The largest payload a packet may carry here: more than any command or State needs.
/// A length beyond it is a bad length (and the packet is dropped).
inline constexpr std::size_t kMaxPayloadBytes = 252;
/// Bytes around the payload: start, two length bytes, type, checksum, end.
inline constexpr std::size_t kPacketOverheadBytes = 6;
inline constexpr std::size_t kMaxPacketBytes = kMaxPayloadBytes + kPacketOverheadBytes;

/// The packet types. The reference numbers AC..CONF_TM, DA, WS, CONF_SER, MV and
/// SPECIAL, and the range GET_IR..GET_SG (19-29); the names within that range are
/// Nomadic's client library's.
enum class Code : std::uint8_t {
  ac = 1,         ///< Accelerations: translation, steering, turret (1/10 in/s^2, 1/10 deg/s^2).
  sp = 2,         ///< Speed limits of position moves (1/10 in/s, 1/10 deg/s).
  pr = 3,         ///< Position, relative (1/10 in, 1/10 deg).
  pa = 4,         ///< Position, absolute: steering and turret angles; translation relative.
  vm = 5,         ///< Velocity mode: runs until the next command or the conf_tm timeout.
  ct = 6,         ///< The sensor mask; the N150's is fixed (no payload).
  gs = 7,         ///< Get the State.
  nak = 8,        ///< Refused (payload: the refused type).
  st = 9,         ///< Stop (decelerate to rest and hold).
  lp = 10,        ///< Limp: motors off.
  tk = 11,        ///< Talk (text to the speech board).
  dp = 12,        ///< Define position: x, y (1/10 in).
  zr = 13,        ///< Zero: the odometry (position, steering and turret angles) to 0 where the base stands.
  conf_ir = 14,   ///< Infrared: history byte, 16 firing-order bytes.
  conf_sn = 15,   ///< Sonars: rate (4 ms units), 16 firing-order bytes (255 ends the order).
  conf_cp = 16,   ///< Compass: mode byte (0 off, 1 on, 2 calibrate).
  conf_ls = 17,   ///< Laser: mode, threshold, width, num_data, processing (s16 each).
  conf_tm = 18,   ///< Command timeout: seconds (one byte, 0 = none); the base stops when it passes.
  get_ir = 19,
  get_sn = 20,
  get_rc = 21,
  get_rv = 22,
  get_ra = 23,
  get_cp = 24,
  get_ls = 25,
  setup_ls = 26,
  get_bp = 27,
  conf_sg = 28,
  get_sg = 29,
  da = 30,        ///< Define angles: steering, turret (1/10 deg).
  ws = 31,        ///< Wait for stop: translation, steering, turret flags, timeout (s); answered when they are still.
  conf_ser = 35,  ///< Serial line: port byte, baud / 100 (s16).
  mv = 43,        ///< Per-axis move: three (mode byte, s16 value); modes in MoveMode.
  special = 128,  ///< Vendor extension: any bytes.
};

/// The axis modes of mv.
enum class MoveMode : std::uint8_t {
  ignore = 0,    ///< The axis goes on as it was.
  velocity = 1,  ///< As vm for this axis.
  relative = 2,  ///< As pr for this axis.
  limp = 3,      ///< This axis's motor off.
};

/// Every code, in numeric order.
std::span<const Code> all_codes();
/// The lower-case name ("vm", "conf_tm", "get_ir").
std::string_view name(Code code);
/// The code of `type`, or nothing for a byte that names no command.
std::optional<Code> code_of(std::uint8_t type);
/// The code named `text` ("vm"), or nothing.
std::optional<Code> code_named(std::string_view text);

}  // namespace cohort::hw::nomad
