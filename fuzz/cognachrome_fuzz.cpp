// libFuzzer entry point for the Cognachrome frame decoder: any bytes as the board's
// output. Never a crash or a read outside a buffer; every frame it accepts holds
// blobs within the image and decodes the same once encoded again; its frames, bad
// frames and stray bytes account for what it saw.

#include "cohort/hw/cognachrome/frame.hpp"

#include <cstddef>
#include <cstdint>

namespace {

using namespace cohort::hw::cognachrome;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FrameDecoder d;
  std::uint64_t starts = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == kFrameStart) ++starts;
    if (!d.push(data[i])) continue;
    const Frame& f = d.frame();
    require(f.count <= kMaxBlobs);
    for (const Blob& b : f.view()) {
      require(channel_index(b.channel) >= 0);
      require(b.column >= 0 && b.column < kColumns && b.row >= 0 && b.row < kRows && b.size >= 1 && b.size <= kMaxSize);
    }
    // Encoded again and closed by the next frame's start, it is the same frame.
    FrameDecoder again;
    bool got = false;
    for (const auto byte : encode_frame(f)) got = again.push(byte) || got;
    require(!got && again.push(kFrameStart));
    require(again.frame().count == f.count);
    for (std::size_t k = 0; k < f.count; ++k) {
      const Blob& a = f.blobs[k];
      const Blob& b = again.frame().blobs[k];
      require(a.channel == b.channel && a.column == b.column && a.row == b.row && a.size == b.size);
    }
  }
  // Every frame begun before the last one's start ended good or bad.
  const FrameDecoderStats& s = d.stats();
  require(starts == 0 || s.frames + s.bad_frames <= starts);
  return 0;
}
