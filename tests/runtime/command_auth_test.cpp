// The team key (docs/security.md): key files, the Signer and the Verifier, and the
// CommandGate and CommandSender the receivers and senders of command-like messages use.

#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/command_gate.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"
#include "cohort/runtime/lcm/signer.hpp"
#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/runtime/lcm/verifier.hpp"

#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_signed.hpp"

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace cohort;
namespace rl = cohort::runtime::lcm;

namespace {

rl::TeamKey key_of(std::uint8_t seed) {
  rl::TeamKey key;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(seed + 3 * i);
  return key;
}

std::vector<std::uint8_t> parameter_change_bytes(double value) {
  lcmt_parameter_change m{};
  m.target_robot_id = lcmt_parameter_change::ALL_ROBOTS;
  m.kind = lcmt_parameter_change::KIND_KEY_VALUE;
  m.key = "base_velocity";
  m.value = value;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  REQUIRE(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())) == static_cast<int>(bytes.size()));
  return bytes;
}

const std::string kParams(lcmtypes::kParamsChannel);

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cohort_key_" + name + "_" + std::to_string(getpid()))).string();
}

}  // namespace

TEST_CASE("a message signed with the team key is taken once, with its payload as it was sent") {
  const rl::TeamKey key = key_of(1);
  rl::Signer signer(key, "mlab:test:1:1");
  rl::Verifier verifier(key);
  const auto message = parameter_change_bytes(2.5);
  std::vector<std::uint8_t> wire;
  REQUIRE(signer.sign(kParams, message, wire));
  std::span<const std::uint8_t> payload;
  REQUIRE(verifier.open(kParams, wire, &payload) == rl::Verdict::accepted);
  CHECK(std::vector<std::uint8_t>(payload.begin(), payload.end()) == message);
  CHECK(verifier.last_sender() == "mlab:test:1:1");
  // The same bytes again are a replay; the next one signed is new.
  CHECK(verifier.open(kParams, wire, &payload) == rl::Verdict::replayed);
  std::vector<std::uint8_t> next;
  REQUIRE(signer.sign(kParams, message, next));
  CHECK(verifier.open(kParams, next, &payload) == rl::Verdict::accepted);
  // An older one, held back and sent after the newer, is a replay too.
  std::vector<std::uint8_t> third, fourth;
  REQUIRE(signer.sign(kParams, message, third));
  REQUIRE(signer.sign(kParams, message, fourth));
  CHECK(verifier.open(kParams, fourth, &payload) == rl::Verdict::accepted);
  CHECK(verifier.open(kParams, third, &payload) == rl::Verdict::replayed);
}

TEST_CASE("a signed message with any byte changed, or signed with another key, is forged") {
  const rl::TeamKey key = key_of(1);
  rl::Signer signer(key, "mlab:test:1:1");
  std::vector<std::uint8_t> wire;
  REQUIRE(signer.sign(kParams, parameter_change_bytes(2.5), wire));
  std::span<const std::uint8_t> payload;
  // Past the fingerprint, every byte: the sender, counter, mac, size and payload. But
  // not the sender's terminating NUL, which LCM's decoder skips without reading: it
  // changes nothing the mac covers (and the copy is a replay all the same).
  const std::size_t sender_nul = 8 + 4 + std::string("mlab:test:1:1").size();
  for (std::size_t at = 8; at < wire.size(); ++at) {
    if (at == sender_nul) continue;
    std::vector<std::uint8_t> changed = wire;
    changed[at] ^= 0x01;
    rl::Verifier verifier(key, LLONG_MIN);
    INFO("byte " << at << " of " << wire.size());
    CHECK(verifier.open(kParams, changed, &payload) == rl::Verdict::forged);
  }
  rl::Signer other(key_of(2), "mlab:test:1:1");
  std::vector<std::uint8_t> forged;
  REQUIRE(other.sign(kParams, parameter_change_bytes(2.5), forged));
  rl::Verifier verifier(key);
  CHECK(verifier.open(kParams, forged, &payload) == rl::Verdict::forged);
  // Signed for one channel, replayed on another: the channel is in the mac.
  CHECK(verifier.open(lcmtypes::kSimControlChannel, wire, &payload) == rl::Verdict::forged);
  CHECK(verifier.open(kParams, wire, &payload) == rl::Verdict::accepted);
}

TEST_CASE("a truncated signed message is forged, an unsigned one, or too short for a fingerprint, is unsigned") {
  const rl::TeamKey key = key_of(1);
  rl::Signer signer(key, "mlab:test:1:1");
  std::vector<std::uint8_t> wire;
  REQUIRE(signer.sign(kParams, parameter_change_bytes(2.5), wire));
  std::span<const std::uint8_t> payload;
  rl::Verifier verifier(key);
  for (std::size_t length = 8; length < wire.size(); ++length) {
    INFO("cut to " << length << " of " << wire.size());
    CHECK(verifier.open(kParams, std::span(wire).first(length), &payload) == rl::Verdict::forged);
  }
  for (std::size_t length = 0; length < 8; ++length)
    CHECK(verifier.open(kParams, std::span(wire).first(length), &payload) == rl::Verdict::not_signed);
  CHECK(verifier.open(kParams, parameter_change_bytes(2.5), &payload) == rl::Verdict::not_signed);
  // None of it was remembered: the whole message is still new.
  CHECK(verifier.open(kParams, wire, &payload) == rl::Verdict::accepted);
}

TEST_CASE("an envelope with no sender, or one longer than 63 characters, is refused even with the right mac") {
  const rl::TeamKey key = key_of(1);
  std::span<const std::uint8_t> payload;
  for (const std::string& sender : {std::string(), std::string(64, 's')}) {
    rl::Signer signer(key, sender);
    std::vector<std::uint8_t> wire;
    REQUIRE(signer.sign(kParams, parameter_change_bytes(1.0), wire));
    rl::Verifier verifier(key, LLONG_MIN);
    CHECK(verifier.open(kParams, wire, &payload) == rl::Verdict::forged);
  }
  CHECK(rl::unique_sender_name("mlab").size() <= 63);
  CHECK(rl::unique_sender_name("mlab") != rl::unique_sender_name("mlab"));
}

TEST_CASE("a sender heard first is taken only above the verifier's floor, a restarted sender goes on above it") {
  const rl::TeamKey key = key_of(1);
  rl::Signer before(key, "console");
  std::vector<std::uint8_t> old_message;
  REQUIRE(before.sign(kParams, parameter_change_bytes(1.0), old_message));
  std::span<const std::uint8_t> payload;
  // A receiver started after the message's time (less the allowance) takes it not.
  rl::Verifier later(key, before.last_counter());
  CHECK(later.open(kParams, old_message, &payload) == rl::Verdict::replayed);
  // The same sender name started again counts on from the wall clock: above its last
  // (a restart takes longer than the millisecond waited here).
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  rl::Signer restarted(key, "console");
  std::vector<std::uint8_t> new_message;
  REQUIRE(restarted.sign(kParams, parameter_change_bytes(1.0), new_message));
  REQUIRE(restarted.last_counter() > before.last_counter());
  rl::Verifier verifier(key);
  CHECK(verifier.open(kParams, old_message, &payload) == rl::Verdict::accepted);
  CHECK(verifier.open(kParams, new_message, &payload) == rl::Verdict::accepted);
  CHECK(verifier.open(kParams, old_message, &payload) == rl::Verdict::replayed);
}

TEST_CASE("a verifier that forgets senders raises its floor, so a forgotten sender's old message stays refused") {
  const rl::TeamKey key = key_of(1);
  rl::Verifier verifier(key, LLONG_MIN);
  std::span<const std::uint8_t> payload;
  rl::Signer first(key, "sender-first");
  std::vector<std::uint8_t> first_message;
  REQUIRE(first.sign(kParams, parameter_change_bytes(1.0), first_message));
  REQUIRE(verifier.open(kParams, first_message, &payload) == rl::Verdict::accepted);
  // Enough senders after it that it is forgotten.
  for (std::size_t i = 0; i < rl::Verifier::kMaxSenders; ++i) {
    rl::Signer s(key, "sender-" + std::to_string(i));
    std::vector<std::uint8_t> wire;
    REQUIRE(s.sign(kParams, parameter_change_bytes(1.0), wire));
    REQUIRE(verifier.open(kParams, wire, &payload) == rl::Verdict::accepted);
  }
  CHECK(verifier.open(kParams, first_message, &payload) == rl::Verdict::replayed);
}

TEST_CASE("a gate without a key takes every message as it is, with one it counts and logs what it refuses") {
  const auto message = parameter_change_bytes(3.0);
  std::span<const std::uint8_t> taken;
  rl::CommandGate open_gate;
  REQUIRE(open_gate.admit(kParams, message, &taken));
  CHECK(taken.data() == message.data());
  CHECK(taken.size() == message.size());
  CHECK(open_gate.counts() == rl::AuthCounts{});

  const rl::TeamKey key = key_of(1);
  std::vector<std::string> log;
  rl::CommandGate gate(&key, [&log](const std::string& line) { log.push_back(line); });
  CHECK(gate.keyed());
  rl::Signer signer(key, "mlab:test:1:1"), stranger(key_of(9), "mlab:test:1:1");
  std::vector<std::uint8_t> good, forged;
  REQUIRE(signer.sign(kParams, message, good));
  REQUIRE(stranger.sign(kParams, message, forged));
  CHECK_FALSE(gate.admit(kParams, message, &taken));
  CHECK_FALSE(gate.admit(kParams, forged, &taken));
  REQUIRE(gate.admit(kParams, good, &taken));
  CHECK(std::vector<std::uint8_t>(taken.begin(), taken.end()) == message);
  CHECK_FALSE(gate.admit(kParams, good, &taken));
  CHECK(gate.counts() == rl::AuthCounts{1, 1, 1, 1});
  REQUIRE(log.size() == 3);
  CHECK(log[0] == "refused an unsigned message on COHORT/PARAMS");
  CHECK(log[1] == "refused a forged message on COHORT/PARAMS");
  CHECK(log[2] == "refused a replayed message on COHORT/PARAMS from mlab:test:1:1");
  // Only the first few are told; all are counted.
  for (int i = 0; i < 10; ++i) CHECK_FALSE(gate.admit(kParams, message, &taken));
  CHECK(gate.counts().unsigned_refused == 11);
  CHECK(log.size() == rl::CommandGate::kLoggedRefusals);
  CHECK(log.back().find("further refusals are only counted") != std::string::npos);
}

TEST_CASE("a command sender without a key publishes the message's own bytes, with one, an envelope the key opens") {
  ::lcm::LCM bus("memq://");
  std::vector<std::vector<std::uint8_t>> heard;
  struct Tap {
    std::vector<std::vector<std::uint8_t>>* heard;
    void on(const ::lcm::ReceiveBuffer* rb, const std::string&) {
      const auto* p = static_cast<const std::uint8_t*>(rb->data);
      heard->emplace_back(p, p + rb->data_size);
    }
  } tap{&heard};
  bus.subscribe(kParams, &Tap::on, &tap);
  lcmt_parameter_change m{};
  m.target_robot_id = lcmt_parameter_change::ALL_ROBOTS;
  m.kind = lcmt_parameter_change::KIND_KEY_VALUE;
  m.key = "base_velocity";
  m.value = 3.0;
  rl::CommandSender plain(bus, nullptr, "test");
  CHECK_FALSE(plain.keyed());
  REQUIRE(plain.publish(kParams, m));
  const rl::TeamKey key = key_of(1);
  rl::CommandSender signing(bus, &key, "test");
  REQUIRE(signing.publish(kParams, m));
  while (bus.handleTimeout(0) > 0) {
  }
  REQUIRE(heard.size() == 2);
  CHECK(heard[0] == parameter_change_bytes(3.0));
  rl::Verifier verifier(key);
  std::span<const std::uint8_t> payload;
  REQUIRE(verifier.open(kParams, heard[1], &payload) == rl::Verdict::accepted);
  CHECK(std::vector<std::uint8_t>(payload.begin(), payload.end()) == heard[0]);
}

TEST_CASE("mlab keygen's key file: written once with mode 0600, read back, refused when others may read it") {
  const std::string path = temp_path("ok");
  std::filesystem::remove(path);
  rl::TeamKey key, again, read;
  std::string error;
  REQUIRE(rl::generate_team_key(&key, &error));
  REQUIRE(rl::generate_team_key(&again, &error));
  CHECK(key.bytes != again.bytes);
  REQUIRE(rl::write_team_key(path, key, false, &error) == rl::TeamKeyError::none);
  struct stat st {};
  REQUIRE(stat(path.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  CHECK(std::filesystem::file_size(path) == 65);
  REQUIRE(rl::read_team_key(path, &read, &error) == rl::TeamKeyError::none);
  CHECK(read.bytes == key.bytes);
  // Not over an existing file, unless told.
  CHECK(rl::write_team_key(path, again, false, &error) == rl::TeamKeyError::io);
  CHECK(error == "'" + path + "' exists (--force replaces it)");
  chmod(path.c_str(), 0644);
  CHECK(rl::read_team_key(path, &read, &error) == rl::TeamKeyError::bad_file);
  CHECK(error.find("readable or writable by its group or others (chmod 600 it)") != std::string::npos);
  REQUIRE(rl::write_team_key(path, again, true, &error) == rl::TeamKeyError::none);
  REQUIRE(stat(path.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  REQUIRE(rl::read_team_key(path, &read, &error) == rl::TeamKeyError::none);
  CHECK(read.bytes == again.bytes);
  std::filesystem::remove(path);
  CHECK(rl::read_team_key(path, &read, &error) == rl::TeamKeyError::io);
  CHECK(error.find("cannot read team key '" + path + "'") == 0);
}

TEST_CASE("a key file of the wrong size or with other than hexadecimal digits is no key") {
  const std::string path = temp_path("bad");
  rl::TeamKey key;
  std::string error;
  for (const std::string& text : {std::string(62, 'a') + "\n", std::string(66, 'a'), std::string(63, 'a') + "g",
                                 std::string(64, 'a') + "\n\n", std::string()}) {
    std::filesystem::remove(path);
    { std::ofstream(path) << text; }
    chmod(path.c_str(), 0600);
    INFO("'" << text << "'");
    CHECK(rl::read_team_key(path, &key, &error) == rl::TeamKeyError::bad_file);
    CHECK(error.find("is not a key: it must hold 64 hexadecimal digits") != std::string::npos);
  }
  std::filesystem::remove(path);
  { std::ofstream(path) << std::string(64, 'F'); }
  chmod(path.c_str(), 0600);
  REQUIRE(rl::read_team_key(path, &key, &error) == rl::TeamKeyError::none);
  CHECK(key.bytes[0] == 0xff);
  std::filesystem::remove(path);
}
