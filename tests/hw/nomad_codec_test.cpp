// The Nomad codec: the reference's example packets byte for byte, sign-magnitude
// integers, every command's payload both ways, the State package, and the decoder's
// drops (bad start byte, length, checksum, end byte).
#include "cohort/hw/nomad/packet.hpp"
#include "cohort/hw/nomad/request.hpp"
#include "cohort/hw/nomad/state.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace cohort::hw::nomad;

namespace {

std::vector<std::uint8_t> bytes_of(const EncodedPacket& p) { return {p.bytes.begin(), p.bytes.begin() + static_cast<long>(p.size)}; }

// Every packet `bytes` decodes to, in order, and the statuses of the bytes that were not incomplete.
struct Decoded {
  std::vector<Packet> packets;
  std::vector<DecodeStatus> events;
};
Decoded decode_all(PacketDecoder& d, const std::vector<std::uint8_t>& bytes) {
  Decoded out;
  for (const auto b : bytes) {
    const DecodeStatus s = d.push(b);
    if (s == DecodeStatus::incomplete) continue;
    out.events.push_back(s);
    if (s == DecodeStatus::packet) out.packets.push_back(d.packet());
  }
  return out;
}

}  // namespace

TEST_CASE("the codec reproduces the reference's example packets byte for byte") {
  CHECK(bytes_of(encode_request(simple(Code::gs))) == std::vector<std::uint8_t>{0x01, 0x02, 0x00, 0x07, 0x0A, 0x5C});
  CHECK(bytes_of(encode_request(vm(100, 0, 0))) ==
        std::vector<std::uint8_t>{0x01, 0x08, 0x00, 0x05, 0x64, 0x00, 0x00, 0x00, 0x00, 0x00, 0x72, 0x5C});
  CHECK(bytes_of(encode_request(vm(-100, 50, 0))) ==
        std::vector<std::uint8_t>{0x01, 0x08, 0x00, 0x05, 0x64, 0x80, 0x32, 0x00, 0x00, 0x00, 0x24, 0x5C});
  CHECK(bytes_of(encode_request(conf_tm(5))) == std::vector<std::uint8_t>{0x01, 0x03, 0x00, 0x12, 0x05, 0x1B, 0x5C});
}

TEST_CASE("the reference's example packets decode to the commands they encode") {
  PacketDecoder d;
  const auto got = decode_all(d, {0x01, 0x08, 0x00, 0x05, 0x64, 0x80, 0x32, 0x00, 0x00, 0x00, 0x24, 0x5C});
  REQUIRE(got.packets.size() == 1);
  Request r;
  REQUIRE(parse_request(got.packets[0], &r));
  CHECK(r.code == Code::vm);
  CHECK(r.values[0] == -100);
  CHECK(r.values[1] == 50);
  CHECK(r.values[2] == 0);
  CHECK(d.stats().packets == 1);
  CHECK(d.stats().dropped() == 0);
}

TEST_CASE("integers are sign-magnitude, not two's complement") {
  CHECK(encode_s16(100) == std::array<std::uint8_t, 2>{0x64, 0x00});
  CHECK(encode_s16(-100) == std::array<std::uint8_t, 2>{0x64, 0x80});
  CHECK(encode_s16(-1) == std::array<std::uint8_t, 2>{0x01, 0x80});
  CHECK(encode_s16(300) == std::array<std::uint8_t, 2>{0x2C, 0x01});
  CHECK(encode_s16(-300) == std::array<std::uint8_t, 2>{0x2C, 0x81});
  CHECK(encode_s16(32767) == std::array<std::uint8_t, 2>{0xFF, 0x7F});
  CHECK(encode_s16(40000) == std::array<std::uint8_t, 2>{0xFF, 0x7F});   // clamped
  CHECK(encode_s16(-40000) == std::array<std::uint8_t, 2>{0xFF, 0xFF});  // clamped
  CHECK(decode_s16(0x00, 0x80) == 0);  // "minus zero"
  for (std::int32_t n = -32767; n <= 32767; n += 97) {
    const auto b = encode_s16(n);
    CHECK(decode_s16(b[0], b[1]) == n);
  }
}

TEST_CASE("every command's payload is parsed back as it was built") {
  for (const Code code : all_codes()) {
    if (code == Code::nak) continue;
    INFO(std::string(name(code)));
    const RequestShape shape = shape_of(code);
    std::vector<std::int32_t> args;
    std::string text;
    if (code == Code::mv) args = {1, 120, 2, -450, 0, 0};
    else if (code == Code::conf_ser) args = {0, 9600};
    else if (code == Code::ws) args = {1, 1, 0, 7};
    else for (std::size_t i = 0; i < shape.values; ++i) args.push_back(static_cast<std::int32_t>(3 + 11 * i));
    if (shape.takes_order) args.insert(args.end(), {4, 0, 15});
    if (shape.takes_bytes) args.insert(args.end(), {0, 255, 7});
    if (shape.takes_text) text = "hello";
    Request built;
    std::string error;
    REQUIRE(make_request(code, args, text, &built, &error));
    const EncodedPacket bytes = encode_request(built);
    PacketDecoder d;
    const auto got = decode_all(d, bytes_of(bytes));
    REQUIRE(got.packets.size() == 1);
    Request parsed;
    REQUIRE(parse_request(got.packets[0], &parsed));
    CHECK(parsed.code == code);
    CHECK(parsed.values == built.values);
    CHECK(parsed.modes == built.modes);
    CHECK(std::vector<std::uint8_t>(parsed.byte_view().begin(), parsed.byte_view().end()) ==
          std::vector<std::uint8_t>(built.byte_view().begin(), built.byte_view().end()));
  }
}

TEST_CASE("conf_sn carries the rate and sixteen order slots, 255 ending a short order") {
  const std::vector<std::uint8_t> order{0, 8, 4};
  const auto bytes = bytes_of(encode_request(conf_sn(10, order)));
  REQUIRE(bytes.size() == 6 + 17);
  CHECK(bytes[3] == 15);
  CHECK(bytes[4] == 10);
  CHECK(bytes[5] == 0);
  CHECK(bytes[6] == 8);
  CHECK(bytes[7] == 4);
  for (std::size_t i = 8; i < 21; ++i) CHECK(bytes[i] == 255);
}

TEST_CASE("a command with the wrong payload for its type is not a request") {
  Packet p;
  p.type = static_cast<std::uint8_t>(Code::vm);
  p.payload_size = 5;
  Request r;
  CHECK_FALSE(parse_request(p, &r));
  p.type = static_cast<std::uint8_t>(Code::gs);
  p.payload_size = 1;
  CHECK_FALSE(parse_request(p, &r));
  p.type = 200;  // no such command
  p.payload_size = 0;
  CHECK_FALSE(parse_request(p, &r));
  p.type = static_cast<std::uint8_t>(Code::nak);
  CHECK_FALSE(parse_request(p, &r));
  // A sensor after the order's end.
  p.type = static_cast<std::uint8_t>(Code::conf_sn);
  p.payload_size = 17;
  p.payload.fill(255);
  p.payload[0] = 4;
  p.payload[3] = 2;
  CHECK_FALSE(parse_request(p, &r));
}

TEST_CASE("make_request refuses wrong counts and values out of their fields") {
  Request r;
  std::string error;
  const std::vector<std::int32_t> two{1, 2};
  CHECK_FALSE(make_request(Code::vm, two, "", &r, &error));
  CHECK(error == "vm: takes T S R, got 2 values");
  const std::vector<std::int32_t> big{40000, 0, 0};
  CHECK_FALSE(make_request(Code::vm, big, "", &r, &error));
  CHECK(error == "vm: a value is within +-32767");
  const std::vector<std::int32_t> seconds{300};
  CHECK_FALSE(make_request(Code::conf_tm, seconds, "", &r, &error));
  CHECK(error == "conf_tm: a value is a byte, 0 to 255");
  const std::vector<std::int32_t> baud{0, 1200};
  CHECK_FALSE(make_request(Code::conf_ser, baud, "", &r, &error));
  CHECK(error == "conf_ser: the base takes 4800, 9600, 19200 or 38400 baud");
  CHECK_FALSE(make_request(Code::nak, {}, "", &r, &error));
  const std::vector<std::int32_t> sonar{4, 16};
  CHECK_FALSE(make_request(Code::conf_sn, sonar, "", &r, &error));
  CHECK(error == "conf_sn: a sensor is 0 to 15");
}

TEST_CASE("the State package round-trips, sonars, bumpers, signs and clock included") {
  State s;
  for (std::size_t i = 0; i < kSonarCount; ++i) s.sonar_in[i] = static_cast<std::uint8_t>(10 * i + 5);
  s.sonar_in[3] = 255;
  s.bumpers = {0x81, 0x00, 0x04};
  s.x_tenth_in = -12345;
  s.y_tenth_in = 32767;
  s.steer_tenth_deg = 3599;
  s.turret_tenth_deg = 900;
  s.translation_tenth_in_s = -240;
  s.steer_tenth_deg_s = 450;
  s.turret_tenth_deg_s = -450;
  s.compass_tenth_deg = 1800;
  s.motor_status = kMotorTranslation | kMotorSteering;
  s.clock_ms = 0x12345678;
  s.voltage_tenth_v = {121, 118};
  Packet p;
  PayloadWriter w(p);
  encode_state(s, w);
  REQUIRE(w.ok());
  REQUIRE(p.payload_size == kStateBytes);
  CHECK(kStateBytes == 42);
  State back;
  REQUIRE(decode_state(p.data(), &back));
  CHECK(back.sonar_in == s.sonar_in);
  CHECK(back.bumpers == s.bumpers);
  CHECK(back.x_tenth_in == -12345);
  CHECK(back.y_tenth_in == 32767);
  CHECK(back.steer_tenth_deg == 3599);
  CHECK(back.turret_tenth_deg == 900);
  CHECK(back.translation_tenth_in_s == -240);
  CHECK(back.steer_tenth_deg_s == 450);
  CHECK(back.turret_tenth_deg_s == -450);
  CHECK(back.compass_tenth_deg == 1800);
  CHECK(back.motor_status == 3);
  CHECK(back.clock_ms == 0x12345678u);
  CHECK(back.voltage_tenth_v == s.voltage_tenth_v);
  CHECK(back.bumper(0));
  CHECK(back.bumper(7));
  CHECK_FALSE(back.bumper(1));
  CHECK(back.bumper(18));
  // The clock is little-endian, the x sign-magnitude.
  CHECK(p.payload[19] == (12345 & 0xFF));
  CHECK(p.payload[20] == ((12345 >> 8) | 0x80));
  CHECK(p.payload[36] == 0x78);
  CHECK(p.payload[39] == 0x12);
  // A State of another length is no State.
  CHECK_FALSE(decode_state(std::span<const std::uint8_t>(p.payload.data(), kStateBytes - 1), &back));
  CHECK_FALSE(decode_state(std::span<const std::uint8_t>(p.payload.data(), kStateBytes + 1), &back));
}

TEST_CASE("a bad start byte drops the byte and the decoder takes the next packet") {
  PacketDecoder d;
  const auto got = decode_all(d, {0x33, 0x5C, 0x01, 0x02, 0x00, 0x07, 0x0A, 0x5C});
  REQUIRE(got.packets.size() == 1);
  CHECK(got.packets[0].type == 7);
  CHECK(got.events == std::vector<DecodeStatus>{DecodeStatus::bad_start, DecodeStatus::bad_start, DecodeStatus::packet});
  CHECK(d.stats().bad_start == 2);
  CHECK(d.stats().dropped() == 2);
}

TEST_CASE("a length too short or too long drops the packet") {
  PacketDecoder d;
  CHECK(decode_all(d, {0x01, 0x01, 0x00}).events == std::vector<DecodeStatus>{DecodeStatus::bad_length});
  CHECK(decode_all(d, {0x01, 0x00, 0x01}).events == std::vector<DecodeStatus>{DecodeStatus::bad_length});  // 256 + 2 > max
  CHECK(decode_all(d, {0x01, 0xFF, 0xFF}).events == std::vector<DecodeStatus>{DecodeStatus::bad_length});
  CHECK(d.stats().bad_length == 3);
  CHECK(d.idle());
}

TEST_CASE("a bad checksum or end byte drops the packet") {
  PacketDecoder d;
  CHECK(decode_all(d, {0x01, 0x02, 0x00, 0x07, 0x0B, 0x5C}).events ==
        std::vector<DecodeStatus>{DecodeStatus::bad_checksum, DecodeStatus::bad_start});
  CHECK(decode_all(d, {0x01, 0x02, 0x00, 0x07, 0x0A, 0x5D}).events == std::vector<DecodeStatus>{DecodeStatus::bad_end});
  CHECK(d.stats().bad_checksum == 1);
  CHECK(d.stats().bad_end == 1);
  CHECK(d.stats().packets == 0);
}

TEST_CASE("the largest payload decodes and one byte more is a bad length") {
  std::vector<std::uint8_t> payload(kMaxPayloadBytes, 0xAB);
  const auto largest = encode_packet(200, payload);
  PacketDecoder d;
  const auto got = decode_all(d, bytes_of(largest));
  REQUIRE(got.packets.size() == 1);
  CHECK(got.packets[0].payload_size == kMaxPayloadBytes);
  const std::size_t too_long = kMaxPayloadBytes + 3;
  CHECK(decode_all(d, {0x01, static_cast<std::uint8_t>(too_long & 0xFF), static_cast<std::uint8_t>(too_long >> 8)})
            .events == std::vector<DecodeStatus>{DecodeStatus::bad_length});
}

TEST_CASE("a reader past the end of a payload yields zeros and says so") {
  const std::vector<std::uint8_t> three{1, 2, 3};
  PayloadReader r(three);
  CHECK(r.s16() == 0x0201);
  CHECK(r.s16() == 0);
  CHECK_FALSE(r.ok());
  CHECK(r.u8() == 0);
  CHECK(r.u32() == 0);
}
