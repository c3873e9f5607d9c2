#pragma once
/// From blobs in the image to things around the robot: a blob's column gives its
/// bearing through the camera's field of view (a pinhole camera looking along the
/// turret), its size its range (a channel's target of size S at 1 m is S/r at r m: a
/// size calibration), and its channel what it is: an object of the channel's colour,
/// or, for a channel trained on a teammate's coloured tape, that teammate.

#include "cohort/hw/cognachrome/frame.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/label.hpp"
#include "cohort/runtime/perception.hpp"

#include <array>
#include <cstdint>

namespace cohort::hw::cognachrome {

/// The blob size, pixels, of a disc `diameter_m` across seen 1 m off by a camera of
/// horizontal field of view `fov_rad` (kColumns wide): sqrt(pi)/2 f D.
double blob_size_at_1m(double diameter_m, double fov_rad);

/// The Nomad 150's body (18 inches across): a teammate's tape, by default.
inline constexpr double kNomad150Diameter_m = 0.4572;

struct ChannelCalibration {
  runtime::Label colour;          ///< What the channel is trained on ("red").
  double size_at_1m = 0.0;        ///< Its target's blob size at 1 m, pixels (> 0).
  std::int32_t robot_id = -1;     ///< >= 0: the channel sees this teammate's tape.
};

struct VisionCalibration {
  double fov_rad = runtime::deg_to_rad(60.0);  ///< Horizontal field of view.
  std::array<ChannelCalibration, kChannels> channels;
  VisionCalibration();  ///< a red, b green, c blue, each a Nomad 150's tape in size.
};

/// Adds `frame`'s blobs to `out` as a robot at `out.pose` whose camera looks along
/// `camera_heading_rad` (world) sees them, `age_s` after the frame: objects (id -1,
/// kind "object", the channel's colour, radius 0) or, for a teammate's channel, that
/// teammate (heading and speed unknown: 0).
void add_blobs(const Frame& frame, const VisionCalibration& calibration, double camera_heading_rad, double age_s,
               runtime::Perception& out);

}  // namespace cohort::hw::cognachrome
