// Damaged and mistyped messages are refused: a buffer cut short, a wrong
// fingerprint, or the bytes of one type offered as another.

#include "memq_receiver.hpp"
#include "message_fixtures.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cohort::lcmtypes::test {
namespace {

/// Decodes `length` bytes of `bytes` as a fresh `Message`; the decoder's result.
template <typename Message>
int decode_as(const std::vector<std::uint8_t>& bytes, std::size_t length) {
  Message message{};
  return message.decode(bytes.data(), 0, static_cast<int>(length));
}

#define COHORT_ALL_LCM_TYPES                                                                           \
  lcmt_vec2, lcmt_pose2, lcmt_obstacle, lcmt_teammate, lcmt_object, lcmt_loop_stats, lcmt_robot_birth,  \
      lcmt_robot_heartbeat, lcmt_robot_death, lcmt_mission_step, lcmt_perception, lcmt_command,         \
      lcmt_robot_status, lcmt_teleautonomy, lcmt_parameter_change, lcmt_sim_control, lcmt_sim_clock,    \
      lcmt_auth_stats, lcmt_signed

/// Those and the console's and the simulator's state messages: every type there is.
#define COHORT_EVERY_LCM_TYPE                                                                      \
  COHORT_ALL_LCM_TYPES, lcmt_mission_progress, lcmt_run_info, lcmt_operator_action, lcmt_operator_request, \
      lcmt_sim_robot, lcmt_sim_object, lcmt_sim_state, lcmt_trait, lcmt_parameter_refusal, lcmt_fault_event

TEMPLATE_TEST_CASE("a whole message decodes to exactly its encoded size", "", COHORT_ALL_LCM_TYPES) {
  const std::vector<std::uint8_t> bytes = encode(make<TestType>());
  CHECK(decode_as<TestType>(bytes, bytes.size()) == static_cast<int>(bytes.size()));
  // Spare room after the message is not read.
  std::vector<std::uint8_t> padded = bytes;
  padded.resize(bytes.size() + 16, 0xAB);
  CHECK(decode_as<TestType>(padded, padded.size()) == static_cast<int>(bytes.size()));
}

TEMPLATE_TEST_CASE("a message cut short at any byte fails to decode", "", COHORT_ALL_LCM_TYPES) {
  const std::vector<std::uint8_t> bytes = encode(make<TestType>());
  REQUIRE(bytes.size() > 8);
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    INFO("cut to " << length << " of " << bytes.size() << " bytes");
    CHECK(decode_as<TestType>(bytes, length) < 0);
  }
}

TEMPLATE_TEST_CASE("a message whose fingerprint has any one bit flipped fails to decode", "",
                   COHORT_ALL_LCM_TYPES) {
  const std::vector<std::uint8_t> bytes = encode(make<TestType>());
  for (std::size_t bit = 0; bit < 64; ++bit) {
    std::vector<std::uint8_t> damaged = bytes;
    damaged[bit / 8] = static_cast<std::uint8_t>(damaged[bit / 8] ^ (1U << (bit % 8)));
    INFO("fingerprint bit " << bit);
    CHECK(decode_as<TestType>(damaged, damaged.size()) < 0);
  }
}

/// `bytes` with the big-endian int32 at `at` replaced by `value`.
std::vector<std::uint8_t> with_int32(std::vector<std::uint8_t> bytes, std::size_t at, std::int32_t value) {
  const auto u = static_cast<std::uint32_t>(value);
  for (int k = 0; k < 4; ++k) bytes[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(u >> (24 - 8 * k));
  return bytes;
}

// A message whose type hash is right but whose counts or string lengths were changed
// (a negative count, a string length of 0 or SIZE_MAX, a count of two billion) once
// made lcm-gen's decoders throw std::length_error out of LCM's dispatch, or allocate
// what the count said. Every int32 of the fixture is overwritten in turn: the decoder
// either refuses the message or reads no more than it was given, and never throws.
TEMPLATE_TEST_CASE("a count or string length the message cannot hold fails to decode, and nothing throws", "",
                   COHORT_EVERY_LCM_TYPE) {
  const std::vector<std::uint8_t> bytes = encode(make<TestType>());
  const std::int32_t values[] = {-1, 0, 1, -2147483647 - 1, 2147483647, 65536, static_cast<std::int32_t>(bytes.size())};
  for (std::size_t at = 8; at + 4 <= bytes.size(); ++at) {
    for (const std::int32_t value : values) {
      const std::vector<std::uint8_t> damaged = with_int32(bytes, at, value);
      INFO("int32 at byte " << at << " set to " << value);
      int decoded = 0;
      CHECK_NOTHROW(decoded = decode_as<TestType>(damaged, damaged.size()));
      CHECK(decoded <= static_cast<int>(damaged.size()));
    }
  }
}

// A string on the wire is a C string: one with a NUL inside (or none at its end) once
// decoded to a std::string that encoded shorter than getEncodedSize() said, so a
// message passed on was cut. Every byte of the fixture set to 0 and to 'x' in turn:
// what still decodes encodes again to exactly the bytes it was read from.
TEMPLATE_TEST_CASE("whatever decodes encodes again to the bytes it came from", "", COHORT_EVERY_LCM_TYPE) {
  const std::vector<std::uint8_t> bytes = encode(make<TestType>());
  for (std::size_t at = 8; at < bytes.size(); ++at) {
    for (const std::uint8_t value : {std::uint8_t{0}, std::uint8_t{'x'}}) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[at] = value;
      TestType message{};
      const int used = message.decode(damaged.data(), 0, static_cast<int>(damaged.size()));
      if (used < 0) continue;
      INFO("byte " << at << " set to " << int{value});
      REQUIRE(message.getEncodedSize() == used);
      std::vector<std::uint8_t> again(static_cast<std::size_t>(used));
      CHECK(message.encode(again.data(), 0, used) == used);
      CHECK(again == std::vector<std::uint8_t>(damaged.begin(), damaged.begin() + used));
    }
  }
}

/// One type's fixture, encoded, and a decoder for the type.
struct Codec {
  std::string name;
  std::vector<std::uint8_t> bytes;
  int (*decode)(const std::vector<std::uint8_t>&, std::size_t);
};

template <typename... Messages>
std::vector<Codec> codecs() {
  return {Codec{Messages::getTypeName(), encode(make<Messages>()), &decode_as<Messages>}...};
}

TEST_CASE("the bytes of one message type fail to decode as any other type") {
  const std::vector<Codec> all = codecs<COHORT_ALL_LCM_TYPES>();
  REQUIRE(all.size() == 19);
  for (const Codec& sent : all) {
    for (const Codec& reader : all) {
      if (sent.name == reader.name) continue;
      INFO(sent.name << " read as " << reader.name);
      CHECK(reader.decode(sent.bytes, sent.bytes.size()) < 0);
    }
  }
}

TEST_CASE("every message type has its own fingerprint") {
  const std::vector<std::int64_t> hashes = {
      lcmt_vec2::getHash(),          lcmt_pose2::getHash(),           lcmt_obstacle::getHash(),
      lcmt_teammate::getHash(),      lcmt_object::getHash(),          lcmt_loop_stats::getHash(),
      lcmt_robot_birth::getHash(),   lcmt_robot_heartbeat::getHash(), lcmt_robot_death::getHash(),
      lcmt_mission_step::getHash(),  lcmt_perception::getHash(),      lcmt_command::getHash(),
      lcmt_robot_status::getHash(),  lcmt_teleautonomy::getHash(),    lcmt_parameter_change::getHash(),
      lcmt_sim_control::getHash(),   lcmt_sim_clock::getHash(),       lcmt_auth_stats::getHash(),
      lcmt_signed::getHash()};
  for (std::size_t i = 0; i < hashes.size(); ++i)
    for (std::size_t j = i + 1; j < hashes.size(); ++j) {
      INFO("types " << i << " and " << j);
      CHECK(hashes[i] != hashes[j]);
    }
}

TEST_CASE("a typed subscription drops a message of another type published on its channel") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  const std::string channel = "COHORT/TEST/MISTYPED";
  Collector<lcmt_robot_status> statuses;
  Collector<lcmt_command> commands;
  REQUIRE(lcm.subscribe(channel, &Collector<lcmt_robot_status>::on_message, &statuses) != nullptr);
  REQUIRE(lcm.subscribe(channel, &Collector<lcmt_command>::on_message, &commands) != nullptr);
  const lcmt_command sent = make<lcmt_command>();
  REQUIRE(lcm.publish(channel, &sent) == 0);
  REQUIRE(lcm.handleTimeout(5000) > 0);
  CHECK(statuses.messages.empty());
  REQUIRE(commands.messages.size() == 1);
  check_same(commands.messages.front(), sent);
}

}  // namespace
}  // namespace cohort::lcmtypes::test
