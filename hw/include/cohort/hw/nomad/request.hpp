#pragma once
/// The commands a host sends a Nomad base, as values in the protocol's units, and
/// their payloads: built by a driver or nomadctl, parsed by the base (the emulator).
/// Payload layouts (docs/hardware.md): ac, sp, pr, pa, vm three s16 (translation,
/// steering, turret); dp (x, y) and da (steering, turret) two s16; conf_tm, conf_cp one
/// byte; conf_sn and conf_ir a byte (rate in 4 ms units, or history) and 16 order
/// bytes, 255 ending the order; ws four bytes (translation, steering, turret flags,
/// timeout s); conf_ls five s16; conf_ser a port byte and baud / 100 (s16); mv three
/// (mode byte, s16); tk, special and ct raw bytes; the rest nothing.

#include "cohort/hw/nomad/packet.hpp"
#include "cohort/hw/nomad/protocol.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace cohort::hw::nomad {

/// The firing order slots of conf_sn and conf_ir.
inline constexpr std::size_t kOrderSlots = 16;
/// Ends a firing order shorter than kOrderSlots.
inline constexpr std::uint8_t kOrderEnd = 255;
/// The most bytes tk, special and ct carry.
inline constexpr std::size_t kMaxRequestBytes = 64;

struct Request {
  Code code = Code::gs;
  /// ac..vm: translation, steering, turret; dp: x, y; da: steering, turret; conf_tm:
  /// seconds; conf_cp: mode; conf_sn: rate (4 ms units); conf_ir: history; ws: the
  /// three flags, then the timeout (s); conf_ls: its five; conf_ser: port, baud; mv:
  /// the three axes' values.
  std::array<std::int32_t, 5> values{};
  std::array<MoveMode, 3> modes{};  ///< mv's per-axis modes.
  /// conf_sn, conf_ir: the firing order (sensor numbers, no 255); tk: the text;
  /// special, ct: the raw bytes.
  std::array<std::uint8_t, kMaxRequestBytes> bytes{};
  std::size_t byte_count = 0;

  std::span<const std::uint8_t> byte_view() const { return {bytes.data(), byte_count}; }
};

/// How many integers make_request takes for `code` (the order's or text's bytes
/// aside), and what they are, for usage messages ("T S R").
struct RequestShape {
  std::size_t values = 0;
  bool takes_order = false;   ///< conf_sn, conf_ir: then up to 16 sensor numbers.
  bool takes_text = false;    ///< tk: one word of text.
  bool takes_bytes = false;   ///< special, ct: any number of byte values.
  std::string_view words;     ///< "T S R", "SECONDS", ...
};
RequestShape shape_of(Code code);

/// A request from integers as a user writes them (nomadctl): the code's values, then
/// order or byte values. False with `error` for a wrong count, a value out of its
/// field's range (s16 +-32767, a byte 0..255, a baud the base cannot take), or nak
/// (a reply, never a request).
bool make_request(Code code, std::span<const std::int32_t> args, std::string_view text, Request* out,
                  std::string* error);

/// The packet of a request (fields clamped to their ranges).
EncodedPacket encode_request(const Request& request);
/// Reads a request a base received; false when its type names no command (or nak) or
/// its payload does not have its code's layout.
bool parse_request(const Packet& packet, Request* out);

/// Builders for what a driver sends, in protocol units.
Request vm(std::int32_t translation, std::int32_t steering, std::int32_t turret);
Request ac(std::int32_t translation, std::int32_t steering, std::int32_t turret);
Request sp(std::int32_t translation, std::int32_t steering, std::int32_t turret);
Request conf_tm(std::uint8_t seconds);
Request conf_sn(std::uint8_t rate_4ms, std::span<const std::uint8_t> order);
Request dp(std::int32_t x, std::int32_t y);
Request da(std::int32_t steering, std::int32_t turret);
Request simple(Code code);  ///< gs, st, lp, zr, ct, get_*: no payload.

}  // namespace cohort::hw::nomad
