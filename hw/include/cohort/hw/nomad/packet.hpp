#pragma once
/// Nomad packets as bytes: the framing (start byte, length, type, payload, checksum,
/// end byte), the sign-magnitude integers payloads carry, and a decoder that takes a
/// line's bytes one at a time. Fixed capacity: nothing here allocates.

#include "cohort/hw/nomad/protocol.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace cohort::hw::nomad {

/// A 16-bit sign-magnitude integer as the protocol writes it: low byte |n| mod 256,
/// high byte |n| / 256 with 0x80 set when n < 0. `n` is clamped to +-32767 first.
std::array<std::uint8_t, 2> encode_s16(std::int32_t n);
/// The inverse: 0x80 in `high` is the sign (so 00 80, "minus zero", reads 0).
std::int32_t decode_s16(std::uint8_t low, std::uint8_t high);

/// A packet's type and payload, as decoded or to be encoded.
struct Packet {
  std::uint8_t type = 0;
  std::size_t payload_size = 0;  ///< <= kMaxPayloadBytes.
  std::array<std::uint8_t, kMaxPayloadBytes> payload{};

  std::span<const std::uint8_t> data() const { return {payload.data(), payload_size}; }
};

/// A packet's bytes on the line.
struct EncodedPacket {
  std::size_t size = 0;
  std::array<std::uint8_t, kMaxPacketBytes> bytes{};

  std::span<const std::uint8_t> view() const { return {bytes.data(), size}; }
};

/// Frames `type` and `payload` (at most kMaxPayloadBytes; more is cut) into a packet.
EncodedPacket encode_packet(std::uint8_t type, std::span<const std::uint8_t> payload);
/// encode_packet of `packet`'s type and payload.
EncodedPacket encode_packet(const Packet& packet);

/// Builds a payload: bytes and sign-magnitude integers appended in order. Past
/// kMaxPayloadBytes it stops and says so (ok() false).
class PayloadWriter {
 public:
  explicit PayloadWriter(Packet& packet) : packet_(packet) { packet_.payload_size = 0; }
  void u8(std::uint8_t value);
  void s16(std::int32_t value);
  /// Little-endian, unsigned.
  void u32(std::uint32_t value);
  void bytes(std::span<const std::uint8_t> values);
  bool ok() const { return ok_; }

 private:
  Packet& packet_;
  bool ok_ = true;
};

/// Reads a payload in order. A read past its end yields 0 and makes ok() false: it
/// never reads outside the payload.
class PayloadReader {
 public:
  explicit PayloadReader(std::span<const std::uint8_t> payload) : payload_(payload) {}
  std::uint8_t u8();
  std::int32_t s16();
  std::uint32_t u32();
  std::size_t remaining() const { return payload_.size() - at_; }
  /// True while no read went past the end.
  bool ok() const { return ok_; }
  /// ok() and every byte read.
  bool done() const { return ok_ && at_ == payload_.size(); }

 private:
  std::span<const std::uint8_t> payload_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

/// What a byte did to the packet being decoded.
enum class DecodeStatus : std::uint8_t {
  incomplete,    ///< Part of a packet; more to come.
  packet,        ///< It completed a good packet (PacketDecoder::packet()).
  bad_start,     ///< Not 0x01 where a packet must start: the byte is dropped.
  bad_length,    ///< A length below 2 (type and checksum) or above kMaxPayloadBytes + 2.
  bad_checksum,  ///< The checksum byte disagrees with the bytes before it.
  bad_end,       ///< Not 0x5C after the checksum.
};

/// True for the four bad_* statuses.
constexpr bool is_drop(DecodeStatus s) { return s != DecodeStatus::incomplete && s != DecodeStatus::packet; }

/// What a decoder has seen.
struct DecoderStats {
  std::uint64_t packets = 0;
  std::uint64_t bad_start = 0;
  std::uint64_t bad_length = 0;
  std::uint64_t bad_checksum = 0;
  std::uint64_t bad_end = 0;
  /// Packets dropped, of every kind.
  std::uint64_t dropped() const { return bad_start + bad_length + bad_checksum + bad_end; }
};

/// Decodes packets from a line, a byte at a time. After a bad byte it starts afresh
/// on the next one (the caller drains the line: docs/hardware.md).
class PacketDecoder {
 public:
  /// Takes the next byte of the line.
  DecodeStatus push(std::uint8_t byte);
  /// The packet the last push completed (valid until the next push).
  const Packet& packet() const { return packet_; }
  /// True between packets (no part of one taken).
  bool idle() const { return stage_ == Stage::start; }
  /// Forgets a packet begun.
  void reset() { stage_ = Stage::start; }
  const DecoderStats& stats() const { return stats_; }

 private:
  enum class Stage : std::uint8_t { start, length_low, length_high, type, payload, checksum, end };
  DecodeStatus drop(DecodeStatus why);
  Stage stage_ = Stage::start;
  std::size_t length_ = 0;  // type + payload + checksum
  std::uint8_t sum_ = 0;
  Packet packet_;
  DecoderStats stats_;
};

}  // namespace cohort::hw::nomad
