#pragma once
/// The Newton Labs Cognachrome vision board's serial output and commands
/// (../shared/reference/hardware-protocols.md; docs/hardware.md). The board tracks
/// colour channels a, b and c; with MissionLab's output format a frame is 0xFF, then
/// one 7-byte record a blob: the channel's letter, then its column, row and size (the
/// square root of its pixel area), each two bytes, high byte first (Cohort's reading:
/// the reference gives no byte order; every value is below 255, so 0xFF never occurs
/// inside a frame). A frame ends where the next begins. Commands: 0xFE then a stream
/// number selects a logical stream (0 monitor, 3 tracking); on the tracking stream,
/// `r` starts, `q` stops, `a<ch>` adds channel ch to the report, `f<n>` sets the
/// filter level (blobs of a size below n are not reported).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace cohort::hw::cognachrome {

inline constexpr std::uint8_t kFrameStart = 0xFF;
inline constexpr std::uint8_t kSelectStream = 0xFE;
inline constexpr std::uint8_t kMonitorStream = 0;
inline constexpr std::uint8_t kTrackingStream = 3;
inline constexpr std::size_t kRecordBytes = 7;
/// The image: columns 0..kColumns-1 left to right, rows 0..kRows-1 top to bottom.
inline constexpr int kColumns = 250;
inline constexpr int kRows = 200;
/// The largest size a blob can have (the whole image).
inline constexpr int kMaxSize = 223;
/// The most blobs a frame carries; a longer one is a bad frame.
inline constexpr std::size_t kMaxBlobs = 16;
inline constexpr std::size_t kChannels = 3;

/// A channel's index (0 for 'a'), or -1 for a letter that is none.
inline int channel_index(std::uint8_t letter) { return letter >= 'a' && letter < 'a' + kChannels ? letter - 'a' : -1; }

struct Blob {
  std::uint8_t channel = 'a';  ///< 'a', 'b' or 'c'.
  int column = 0;              ///< Of its centre, 0..kColumns-1.
  int row = 0;                 ///< 0..kRows-1.
  int size = 0;                ///< Square root of its area in pixels, 1..kMaxSize.
};

struct Frame {
  std::array<Blob, kMaxBlobs> blobs{};
  std::size_t count = 0;
  std::span<const Blob> view() const { return {blobs.data(), count}; }
};

/// A frame's bytes (values clamped to their ranges; at most kMaxBlobs blobs).
std::vector<std::uint8_t> encode_frame(const Frame& frame);

struct FrameDecoderStats {
  std::uint64_t frames = 0;
  std::uint64_t bad_frames = 0;   ///< A channel that is none, a value out of range, a part record, too many blobs.
  std::uint64_t stray_bytes = 0;  ///< Bytes outside any frame (before the first 0xFF, after a bad frame).
};

/// Decodes the board's output a byte at a time. Never holds more than one frame.
class FrameDecoder {
 public:
  /// Takes the next byte; true when it completed a frame (frame() holds it: the frame
  /// that ended where this byte began the next).
  bool push(std::uint8_t byte);
  const Frame& frame() const { return done_; }
  const FrameDecoderStats& stats() const { return stats_; }

 private:
  bool close_frame();
  bool in_frame_ = false;
  std::array<std::uint8_t, kRecordBytes> record_{};
  std::size_t record_at_ = 0;
  Frame building_;
  Frame done_;
  FrameDecoderStats stats_;
};

}  // namespace cohort::hw::cognachrome
