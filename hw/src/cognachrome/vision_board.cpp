#include "cohort/hw/cognachrome/vision_board.hpp"

#include "cohort/hw/serial_port_stream.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace cohort::hw::cognachrome {

std::unique_ptr<VisionBoard> VisionBoard::open(const VisionBoardConfig& config, std::string* error) {
  std::unique_ptr<VisionBoard> board(new VisionBoard(config));
  if (!board->connect(error)) return nullptr;
  return board;
}

bool VisionBoard::connect(std::string* error) {
  last_try_ = Clock::now();
  auto line = SerialPortStream::open(config_.device, config_.baud, error);
  if (!line) return false;
  // The tracking stream, every channel in the report, the filter, and go.
  std::vector<std::uint8_t> setup{kSelectStream, kTrackingStream};
  for (std::size_t c = 0; c < kChannels; ++c) {
    setup.push_back('a');
    setup.push_back(static_cast<std::uint8_t>('a' + c));
  }
  setup.push_back('f');
  setup.push_back(static_cast<std::uint8_t>('0' + std::clamp(config_.filter, 0, 9)));
  setup.push_back('r');
  line->flush_input();
  if (!line->write(setup)) {
    if (error) *error = config_.device + ": the vision board's line is gone";
    return false;
  }
  line_ = std::move(line);
  decoder_ = FrameDecoder();
  ++stats_.connects;
  return true;
}

void VisionBoard::lose() {
  const FrameDecoderStats& d = decoder_.stats();
  before_.frames += d.frames;
  before_.bad_frames += d.bad_frames;
  before_.stray_bytes += d.stray_bytes;
  decoder_ = FrameDecoder();
  line_.reset();
  ++stats_.lost_lines;
}

void VisionBoard::poll() {
  if (!line_) {
    if (Clock::now() - last_try_ < std::chrono::duration<double>(config_.reconnect_period_s)) return;
    std::string ignored;
    if (!connect(&ignored)) return;
  }
  std::array<std::uint8_t, 512> buffer{};
  for (int reads = 0; reads < 16; ++reads) {
    const ReadResult r = line_->read(buffer, 0);
    if (r.closed) return lose();
    for (std::size_t i = 0; i < r.count; ++i)
      if (decoder_.push(buffer[i])) {
        latest_ = decoder_.frame();
        have_frame_ = true;
        latest_at_ = Clock::now();
      }
    if (r.count < buffer.size()) return;
  }
}

const Frame* VisionBoard::latest(double* age_s) const {
  if (!have_frame_) return nullptr;
  const double age = std::chrono::duration<double>(Clock::now() - latest_at_).count();
  if (age > config_.stale_after_s) return nullptr;
  if (age_s) *age_s = age;
  return &latest_;
}

VisionBoardStats VisionBoard::stats() const {
  VisionBoardStats s = stats_;
  s.decoder = before_;
  s.decoder.frames += decoder_.stats().frames;
  s.decoder.bad_frames += decoder_.stats().bad_frames;
  s.decoder.stray_bytes += decoder_.stats().stray_bytes;
  return s;
}

}  // namespace cohort::hw::cognachrome
