// libFuzzer entry point for the Nomad codec: any bytes as a line from a base (or a
// host). Never a crash, a hang or a read outside a buffer; every packet the decoder
// accepts is the bytes it came from, framed again; a request or State it parses means
// the same once encoded again; the host's client, handed the bytes as a reply, ends
// in one of its replies with its counters adding up.

#include "cohort/hw/byte_stream.hpp"
#include "cohort/hw/nomad/client.hpp"
#include "cohort/hw/nomad/packet.hpp"
#include "cohort/hw/nomad/request.hpp"
#include "cohort/hw/nomad/state.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace {

using namespace cohort::hw;
using namespace cohort::hw::nomad;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

// A line that hands out the input, a few bytes a read, and is gone when it is used up.
class InputStream final : public ByteStream {
 public:
  InputStream(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool write(std::span<const std::uint8_t>) override { return at_ < size_; }
  ReadResult read(std::span<std::uint8_t> out, int) override {
    if (at_ >= size_) return {0, true};
    const std::size_t n = std::min({out.size(), size_ - at_, std::size_t{1} + data_[at_] % 7});
    std::memcpy(out.data(), data_ + at_, n);
    at_ += n;
    return {n, false};
  }
  void flush_input() override {}
  bool is_open() const override { return at_ < size_; }
  const std::string& name() const override { return name_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::string name_ = "fuzz";
};

bool same(const Request& a, const Request& b) {
  return a.code == b.code && a.values == b.values && a.modes == b.modes && a.byte_count == b.byte_count &&
         std::equal(a.bytes.begin(), a.bytes.begin() + static_cast<long>(a.byte_count), b.bytes.begin());
}

bool same(const State& a, const State& b) {
  return a.sonar_in == b.sonar_in && a.bumpers == b.bumpers && a.x_tenth_in == b.x_tenth_in &&
         a.y_tenth_in == b.y_tenth_in && a.steer_tenth_deg == b.steer_tenth_deg &&
         a.turret_tenth_deg == b.turret_tenth_deg && a.translation_tenth_in_s == b.translation_tenth_in_s &&
         a.steer_tenth_deg_s == b.steer_tenth_deg_s && a.turret_tenth_deg_s == b.turret_tenth_deg_s &&
         a.compass_tenth_deg == b.compass_tenth_deg && a.motor_status == b.motor_status && a.clock_ms == b.clock_ms &&
         a.voltage_tenth_v == b.voltage_tenth_v;
}

// The packet decoder over the whole input.
void decode_line(const std::uint8_t* data, std::size_t size) {
  PacketDecoder d;
  std::size_t begun = 0;  // where the packet being decoded began
  std::uint64_t events = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (d.idle()) begun = i;
    const DecodeStatus s = d.push(data[i]);
    if (s == DecodeStatus::incomplete) continue;
    ++events;
    if (is_drop(s)) continue;
    const Packet& p = d.packet();
    require(p.payload_size <= kMaxPayloadBytes);
    // Framed again, the packet is the very bytes it came from.
    const EncodedPacket again = encode_packet(p);
    require(again.size == i + 1 - begun);
    require(std::memcmp(again.bytes.data(), data + begun, again.size) == 0);
    Request r;
    if (parse_request(p, &r)) {
      Packet q;
      PacketDecoder e;
      const EncodedPacket bytes = encode_request(r);
      bool got = false;
      for (std::size_t k = 0; k < bytes.size; ++k)
        if (e.push(bytes.bytes[k]) == DecodeStatus::packet) {
          q = e.packet();
          got = true;
        }
      require(got);
      Request back;
      require(parse_request(q, &back));
      require(same(r, back));
    }
    State st;
    if (decode_state(p.data(), &st)) {
      Packet q;
      PayloadWriter w(q);
      encode_state(st, w);
      require(w.ok() && q.payload_size == kStateBytes);
      State back;
      require(decode_state(q.data(), &back));
      require(same(st, back));
    }
  }
  const DecoderStats& stats = d.stats();
  require(stats.packets + stats.dropped() == events);
}

// The host's client with the input as what comes back to a gs.
void client_reply(const std::uint8_t* data, std::size_t size) {
  InputStream line(data, size);
  Client client(line, {1000, 1});
  State state;
  const Reply reply = client.send(simple(Code::gs), &state);
  const ClientStats& s = client.stats();
  require(s.commands == 1);
  require(s.states + s.naks + s.timeouts + s.dropped <= 1);
  switch (reply) {
    case Reply::state: require(s.states == 1); break;
    case Reply::nak: require(s.naks == 1); break;
    case Reply::dropped: require(s.dropped == 1); break;
    case Reply::timeout: require(s.timeouts == 1); break;
    case Reply::closed: require(s.states + s.naks + s.dropped == 0); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  decode_line(data, size);
  client_reply(data, size);
  return 0;
}
