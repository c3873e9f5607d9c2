#include "cohort/hw/cognachrome/frame.hpp"

#include <algorithm>

namespace cohort::hw::cognachrome {
namespace {

void put16(std::vector<std::uint8_t>& out, int v, int max) {
  const int c = std::clamp(v, 0, max);
  out.push_back(static_cast<std::uint8_t>(c >> 8));
  out.push_back(static_cast<std::uint8_t>(c & 0xFF));
}

}  // namespace

std::vector<std::uint8_t> encode_frame(const Frame& frame) {
  std::vector<std::uint8_t> out;
  out.push_back(kFrameStart);
  for (std::size_t i = 0; i < std::min(frame.count, kMaxBlobs); ++i) {
    const Blob& b = frame.blobs[i];
    out.push_back(channel_index(b.channel) >= 0 ? b.channel : static_cast<std::uint8_t>('a'));
    put16(out, b.column, kColumns - 1);
    put16(out, b.row, kRows - 1);
    put16(out, b.size, kMaxSize);
  }
  return out;
}

bool FrameDecoder::close_frame() {
  in_frame_ = false;
  if (record_at_ != 0) {
    ++stats_.bad_frames;  // a record cut short
    return false;
  }
  done_ = building_;
  ++stats_.frames;
  return true;
}

bool FrameDecoder::push(std::uint8_t byte) {
  if (byte == kFrameStart) {
    const bool completed = in_frame_ && close_frame();
    in_frame_ = true;
    building_.count = 0;
    record_at_ = 0;
    return completed;
  }
  if (!in_frame_) {
    ++stats_.stray_bytes;
    return false;
  }
  record_[record_at_++] = byte;
  if (record_at_ < kRecordBytes) return false;
  record_at_ = 0;
  Blob b;
  b.channel = record_[0];
  b.column = record_[1] << 8 | record_[2];
  b.row = record_[3] << 8 | record_[4];
  b.size = record_[5] << 8 | record_[6];
  if (channel_index(b.channel) < 0 || b.column >= kColumns || b.row >= kRows || b.size < 1 || b.size > kMaxSize ||
      building_.count == kMaxBlobs) {
    ++stats_.bad_frames;
    in_frame_ = false;  // what follows until the next frame is stray
    return false;
  }
  building_.blobs[building_.count++] = b;
  return false;
}

}  // namespace cohort::hw::cognachrome
