#include "cohort/hw/emulator/cognachrome_board.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::hw::emulator {

using namespace cohort::hw::cognachrome;

void CognachromeBoard::receive(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) {
    if (pending_ == kSelectStream) {
      stream_ = b;
      pending_ = 0;
      continue;
    }
    if (pending_ == 'a') {
      if (const int k = channel_index(b); k >= 0) reported_[static_cast<std::size_t>(k)] = true;
      pending_ = 0;
      continue;
    }
    if (pending_ == 'f') {
      if (b >= '0' && b <= '9') filter_ = b - '0';
      pending_ = 0;
      continue;
    }
    if (b == kSelectStream) {
      pending_ = b;
    } else if (stream_ == kTrackingStream) {
      if (b == 'r') tracking_ = true;
      else if (b == 'q') tracking_ = false;
      else if (b == 'a' || b == 'f') pending_ = b;
    }
  }
}

void CognachromeBoard::add(const Vec2& eye_m, double heading_rad, const SceneView& view, int channel,
                           const Vec2& centre_m, double radius_m, std::int32_t target_id, Frame* out) const {
  if (out->count == kMaxBlobs) return;
  const Vec2 to = centre_m - eye_m;
  const double range = to.norm();
  if (range <= radius_m + 0.05) return;
  const double bearing = runtime::wrap_angle(runtime::direction_of(to) - heading_rad);
  if (std::abs(bearing) >= config_.fov_rad / 2.0) return;
  // Hidden behind something nearer than the target's near side (the target itself aside).
  SceneView others = view;
  std::vector<MovingCircle> robots;
  for (const auto& r : view.robots)
    if (r.id != target_id) robots.push_back(r);
  others.robots = robots;
  const double nearer = ray_distance(others, eye_m, runtime::direction_of(to), range - radius_m - 0.01);
  if (std::isfinite(nearer)) return;
  const double f = (kColumns / 2.0) / std::tan(config_.fov_rad / 2.0);
  const double size = std::sqrt(runtime::kPi) / 2.0 * f * (2.0 * radius_m) / range;
  if (size < std::max(1, filter_)) return;
  Blob& b = out->blobs[out->count++];
  b.channel = static_cast<std::uint8_t>('a' + channel);
  b.column = std::clamp(static_cast<int>(std::floor(kColumns / 2.0 - f * std::tan(bearing))), 0, kColumns - 1);
  const double below = config_.camera_height_m - radius_m;  // the target's centre under the camera
  b.row = std::clamp(static_cast<int>(std::floor(kRows / 2.0 + f * below / range)), 0, kRows - 1);
  b.size = std::clamp(static_cast<int>(std::lround(size)), 1, kMaxSize);
}

bool CognachromeBoard::frame_due(double time_s, const Vec2& eye_m, double heading_rad, const SceneView& view,
                                 std::span<const TapedRobot> robots, Frame* out) {
  if (!tracking() || time_s < next_frame_s_) return false;
  next_frame_s_ = std::max(next_frame_s_ + config_.frame_period_s, time_s);
  out->count = 0;
  for (std::size_t k = 0; k < kChannels; ++k) {
    if (!reported_[k]) continue;
    const runtime::Label& colour = config_.channel_colours[k];
    if (colour.empty()) continue;
    if (view.scene != nullptr)
      for (const auto& o : view.scene->objects)
        if (o.inside < 0 && o.carried_by < 0 && o.colour == colour)
          add(eye_m, heading_rad, view, static_cast<int>(k), o.position_m, o.radius_m, -2, out);
    for (const auto& r : robots)
      if (r.body.id != view.self_id && r.tape == colour)
        add(eye_m, heading_rad, view, static_cast<int>(k), r.body.centre_m, r.body.radius_m, r.body.id, out);
  }
  ++frames_;
  return true;
}

}  // namespace cohort::hw::emulator
