#include "cohort/hw/nomad/client.hpp"

#include <array>
#include <chrono>

namespace cohort::hw::nomad {

const char* to_string(Reply reply) {
  switch (reply) {
    case Reply::state: return "state";
    case Reply::nak: return "nak";
    case Reply::timeout: return "timeout";
    case Reply::dropped: return "dropped";
    case Reply::closed: return "closed";
  }
  return "?";
}

Client::Client(ByteStream& stream, const ClientConfig& config) : stream_(stream), config_(config) {}

void Client::drain() {
  decoder_.reset();
  std::array<std::uint8_t, 64> sink{};
  for (;;) {
    const ReadResult r = stream_.read(sink, config_.drain_quiet_ms);
    if (r.closed || r.count == 0) return;
    stats_.drained_bytes += r.count;
  }
}

Reply Client::send(const Request& request, State* state) {
  ++stats_.commands;
  if (!stream_.is_open()) return Reply::closed;
  stream_.flush_input();
  decoder_.reset();
  const EncodedPacket out = encode_request(request);
  if (!stream_.write(out.view())) return Reply::closed;

  int wait_ms = config_.reply_timeout_ms;
  if (request.code == Code::ws) wait_ms += 1000 * request.values[3];
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(wait_ms);
  std::array<std::uint8_t, 64> buffer{};
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      ++stats_.timeouts;
      return Reply::timeout;
    }
    const ReadResult r = stream_.read(buffer, static_cast<int>(left));
    if (r.closed) return Reply::closed;
    for (std::size_t i = 0; i < r.count; ++i) {
      const DecodeStatus s = decoder_.push(buffer[i]);
      if (is_drop(s)) {
        ++stats_.dropped;
        drain();
        return Reply::dropped;
      }
      if (s != DecodeStatus::packet) continue;
      const Packet& p = decoder_.packet();
      if (p.type == static_cast<std::uint8_t>(Code::nak)) {
        ++stats_.naks;
        return Reply::nak;
      }
      if (p.type != static_cast<std::uint8_t>(request.code)) {
        ++stats_.dropped;
        ++stats_.wrong_type;
        drain();
        return Reply::dropped;
      }
      if (!decode_state(p.data(), state)) {
        ++stats_.dropped;
        ++stats_.bad_state;
        drain();
        return Reply::dropped;
      }
      ++stats_.states;
      return Reply::state;
    }
  }
}

}  // namespace cohort::hw::nomad
