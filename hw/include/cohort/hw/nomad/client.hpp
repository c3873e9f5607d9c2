#pragma once
/// The host's side of the Nomad protocol: one command out, its reply in, with the
/// reference's host timing. Before each command, stale input is flushed; the reply
/// must come within the reply timeout (1 s), with no retransmission; a reply with a
/// bad start byte, length, checksum or end byte, or of another type, is dropped, the
/// line drained, and the drop counted.

#include "cohort/hw/byte_stream.hpp"
#include "cohort/hw/nomad/packet.hpp"
#include "cohort/hw/nomad/request.hpp"
#include "cohort/hw/nomad/state.hpp"

#include <cstdint>

namespace cohort::hw::nomad {

struct ClientConfig {
  int reply_timeout_ms = 1000;  ///< How long a reply may take, ms (> 0).
  /// Draining after a bad reply ends when the line has been quiet this long, ms.
  int drain_quiet_ms = 20;
};

/// How a command went.
enum class Reply : std::uint8_t {
  state,      ///< Answered with a State.
  nak,        ///< Refused by the base.
  timeout,    ///< No whole reply within the timeout.
  dropped,    ///< A bad reply (dropped; the line drained).
  closed,     ///< The line is gone (unplugged).
};

/// "state", "nak", "timeout", "dropped", "closed".
const char* to_string(Reply reply);

struct ClientStats {
  std::uint64_t commands = 0;
  std::uint64_t states = 0;
  std::uint64_t naks = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t dropped = 0;      ///< Bad replies: the decoder's drops, wrong types and State sizes.
  std::uint64_t wrong_type = 0;   ///< Of those, good packets of another type than the command's.
  std::uint64_t bad_state = 0;    ///< Of those, a reply whose State was not kStateBytes long.
  std::uint64_t drained_bytes = 0;
};

class Client {
 public:
  /// `stream` must outlive the client.
  explicit Client(ByteStream& stream, const ClientConfig& config = {});
  /// Sends `request` and waits for its reply; on Reply::state, `*state` holds it.
  /// ws waits its own timeout on top of the reply timeout.
  Reply send(const Request& request, State* state);
  const ClientStats& stats() const { return stats_; }
  const DecoderStats& decoder_stats() const { return decoder_.stats(); }
  ByteStream& stream() { return stream_; }

 private:
  void drain();
  ByteStream& stream_;
  ClientConfig config_;
  PacketDecoder decoder_;
  ClientStats stats_;
};

}  // namespace cohort::hw::nomad
