#include "cohort/hw/nomad/packet.hpp"

#include <algorithm>
#include <cstdlib>

namespace cohort::hw::nomad {

std::array<std::uint8_t, 2> encode_s16(std::int32_t n) {
  const std::int32_t clamped = std::clamp(n, -32767, 32767);
  const auto magnitude = static_cast<std::uint32_t>(std::abs(clamped));
  auto high = static_cast<std::uint8_t>(magnitude >> 8);
  if (clamped < 0) high = static_cast<std::uint8_t>(high | 0x80);
  return {static_cast<std::uint8_t>(magnitude & 0xFF), high};
}

std::int32_t decode_s16(std::uint8_t low, std::uint8_t high) {
  const std::int32_t magnitude = low | ((high & 0x7F) << 8);
  return (high & 0x80) != 0 ? -magnitude : magnitude;
}

EncodedPacket encode_packet(std::uint8_t type, std::span<const std::uint8_t> payload) {
  EncodedPacket out;
  const std::size_t n = std::min(payload.size(), kMaxPayloadBytes);
  const std::size_t length = n + 2;  // type, payload, checksum
  auto& b = out.bytes;
  b[0] = kStartByte;
  b[1] = static_cast<std::uint8_t>(length & 0xFF);
  b[2] = static_cast<std::uint8_t>(length >> 8);
  b[3] = type;
  std::copy_n(payload.begin(), n, b.begin() + 4);
  unsigned sum = 0;
  for (std::size_t i = 0; i < 4 + n; ++i) sum += b[i];
  b[4 + n] = static_cast<std::uint8_t>(sum & 0xFF);
  b[5 + n] = kEndByte;
  out.size = n + kPacketOverheadBytes;
  return out;
}

EncodedPacket encode_packet(const Packet& packet) { return encode_packet(packet.type, packet.data()); }

void PayloadWriter::u8(std::uint8_t value) {
  if (packet_.payload_size >= kMaxPayloadBytes) {
    ok_ = false;
    return;
  }
  packet_.payload[packet_.payload_size++] = value;
}

void PayloadWriter::s16(std::int32_t value) {
  const auto b = encode_s16(value);
  u8(b[0]);
  u8(b[1]);
}

void PayloadWriter::u32(std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) u8(static_cast<std::uint8_t>((value >> shift) & 0xFF));
}

void PayloadWriter::bytes(std::span<const std::uint8_t> values) {
  for (const auto v : values) u8(v);
}

std::uint8_t PayloadReader::u8() {
  if (at_ >= payload_.size()) {
    ok_ = false;
    return 0;
  }
  return payload_[at_++];
}

std::int32_t PayloadReader::s16() {
  if (remaining() < 2) {
    ok_ = false;
    at_ = payload_.size();
    return 0;
  }
  const std::uint8_t low = payload_[at_];
  const std::uint8_t high = payload_[at_ + 1];
  at_ += 2;
  return decode_s16(low, high);
}

std::uint32_t PayloadReader::u32() {
  if (remaining() < 4) {
    ok_ = false;
    at_ = payload_.size();
    return 0;
  }
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(payload_[at_ + static_cast<std::size_t>(i)]) << (8 * i);
  at_ += 4;
  return v;
}

DecodeStatus PacketDecoder::drop(DecodeStatus why) {
  stage_ = Stage::start;
  switch (why) {
    case DecodeStatus::bad_start: ++stats_.bad_start; break;
    case DecodeStatus::bad_length: ++stats_.bad_length; break;
    case DecodeStatus::bad_checksum: ++stats_.bad_checksum; break;
    case DecodeStatus::bad_end: ++stats_.bad_end; break;
    case DecodeStatus::incomplete:
    case DecodeStatus::packet: break;
  }
  return why;
}

DecodeStatus PacketDecoder::push(std::uint8_t byte) {
  switch (stage_) {
    case Stage::start:
      if (byte != kStartByte) return drop(DecodeStatus::bad_start);
      sum_ = byte;
      stage_ = Stage::length_low;
      return DecodeStatus::incomplete;
    case Stage::length_low:
      length_ = byte;
      sum_ = static_cast<std::uint8_t>(sum_ + byte);
      stage_ = Stage::length_high;
      return DecodeStatus::incomplete;
    case Stage::length_high:
      length_ |= static_cast<std::size_t>(byte) << 8;
      sum_ = static_cast<std::uint8_t>(sum_ + byte);
      if (length_ < 2 || length_ > kMaxPayloadBytes + 2) return drop(DecodeStatus::bad_length);
      stage_ = Stage::type;
      return DecodeStatus::incomplete;
    case Stage::type:
      packet_.type = byte;
      packet_.payload_size = 0;
      sum_ = static_cast<std::uint8_t>(sum_ + byte);
      stage_ = length_ == 2 ? Stage::checksum : Stage::payload;
      return DecodeStatus::incomplete;
    case Stage::payload:
      packet_.payload[packet_.payload_size++] = byte;
      sum_ = static_cast<std::uint8_t>(sum_ + byte);
      if (packet_.payload_size + 2 == length_) stage_ = Stage::checksum;
      return DecodeStatus::incomplete;
    case Stage::checksum:
      if (byte != sum_) return drop(DecodeStatus::bad_checksum);
      stage_ = Stage::end;
      return DecodeStatus::incomplete;
    case Stage::end:
      if (byte != kEndByte) return drop(DecodeStatus::bad_end);
      stage_ = Stage::start;
      ++stats_.packets;
      return DecodeStatus::packet;
  }
  return DecodeStatus::incomplete;
}

}  // namespace cohort::hw::nomad
