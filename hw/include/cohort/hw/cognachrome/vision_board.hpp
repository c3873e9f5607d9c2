#pragma once
/// The host's side of the Cognachrome line: the board set up for tracking (the
/// tracking stream, the channels, the filter, started), then its frames taken as they
/// come, without waiting. The latest whole frame is what the robot sees; one older
/// than `stale_after_s` is none. A line that goes away is reopened every
/// `reconnect_period_s` and the board set up again.

#include "cohort/hw/byte_stream.hpp"
#include "cohort/hw/cognachrome/frame.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace cohort::hw::cognachrome {

struct VisionBoardConfig {
  std::string device;
  std::int32_t baud = 38400;
  int filter = 2;                  ///< `f<n>`: blobs of a size below it are not reported (0..9).
  double stale_after_s = 0.5;
  double reconnect_period_s = 1.0;
};

struct VisionBoardStats {
  std::uint64_t connects = 0;
  std::uint64_t lost_lines = 0;
  FrameDecoderStats decoder;  ///< Summed over every connection.
};

class VisionBoard {
 public:
  /// Opens the line and sets the board up. Null with `error` when it cannot be opened.
  static std::unique_ptr<VisionBoard> open(const VisionBoardConfig& config, std::string* error);
  /// Takes what has arrived (never waits); reopens a gone line when it is time.
  void poll();
  /// The latest whole frame and how old it is; null when there is none younger than
  /// stale_after_s.
  const Frame* latest(double* age_s) const;
  /// Whether the line is open.
  bool connected() const { return line_ != nullptr; }
  VisionBoardStats stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  explicit VisionBoard(const VisionBoardConfig& config) : config_(config) {}
  bool connect(std::string* error);
  void lose();
  VisionBoardConfig config_;
  std::unique_ptr<ByteStream> line_;
  FrameDecoder decoder_;
  FrameDecoderStats before_;  // of earlier connections
  Frame latest_;
  bool have_frame_ = false;
  Clock::time_point latest_at_{};
  Clock::time_point last_try_{};
  VisionBoardStats stats_;
};

}  // namespace cohort::hw::cognachrome
