#pragma once
/// An emulated Cognachrome board on a robot's turret: it takes the host's commands
/// (the stream, the channels, the filter, start and stop) and, while it tracks, makes
/// a frame 30 times a second of what its camera sees of the scene: the overlay's
/// objects whose colour a channel is trained on, and the other robots' coloured tape,
/// each a blob where a pinhole camera along the turret would image it (its column from
/// the bearing, its size from its width and range), unless a wall, an obstacle or a
/// robot stands in the way.

#include "cohort/hw/cognachrome/frame.hpp"
#include "cohort/hw/emulator/world_geometry.hpp"
#include "cohort/runtime/label.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace cohort::hw::emulator {

struct CognachromeConfig {
  std::array<runtime::Label, cognachrome::kChannels> channel_colours{"red", "green", "blue"};
  double fov_rad = runtime::deg_to_rad(60.0);  ///< The camera's horizontal field of view.
  double camera_height_m = 0.6;                ///< Above the floor.
  double frame_period_s = 1.0 / 30.0;
};

/// A robot the camera may see: its body and its tape's colour ("" none).
struct TapedRobot {
  MovingCircle body;
  runtime::Label tape;
};

class CognachromeBoard {
 public:
  explicit CognachromeBoard(const CognachromeConfig& config) : config_(config) {}

  /// Takes bytes from the host.
  void receive(std::span<const std::uint8_t> bytes);
  /// The frame due at `time_s`, if one is (the board tracks, on the tracking stream,
  /// and a frame period has passed): the camera at `eye_m` looking along
  /// `heading_rad`, in `view` (its robot is self), seeing `robots`.
  bool frame_due(double time_s, const Vec2& eye_m, double heading_rad, const SceneView& view,
                 std::span<const TapedRobot> robots, cognachrome::Frame* out);

  bool tracking() const { return tracking_ && stream_ == cognachrome::kTrackingStream; }
  std::uint64_t frames() const { return frames_; }

 private:
  void add(const Vec2& eye_m, double heading_rad, const SceneView& view, int channel, const Vec2& centre_m,
           double radius_m, std::int32_t target_id, cognachrome::Frame* out) const;
  CognachromeConfig config_;
  int stream_ = cognachrome::kMonitorStream;
  bool tracking_ = false;
  std::array<bool, cognachrome::kChannels> reported_{};
  int filter_ = 0;
  std::uint8_t pending_ = 0;  // a command letter waiting for its argument ('a', 'f', 0xFE)
  double next_frame_s_ = 0.0;
  std::uint64_t frames_ = 0;
};

}  // namespace cohort::hw::emulator
